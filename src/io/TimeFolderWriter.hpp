#pragma once
// Atomic time-folder writes (DESIGN §3): everything goes into a temporary folder beside the
// target, which is renamed when complete, so an interrupted run never leaves a half-written
// time folder. Extra text files (restart state: uniform/time, wave-maker state, ...) travel
// in the same folder.
//
// Names used beside the target (all start with '.', so that no reader takes them for a time):
//   .tmp.<name>.<pid>   the folder (or file) being written by process <pid>
//   .old.<name>.<pid>   the previous folder, only while it is being replaced (where the file
//                       system cannot exchange two names atomically)
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph {

using TextFiles = std::vector<std::pair<std::string, std::string>>;  // relative path, content

// Writes <timeDir>/particles.h5, particles.xmf and the text files atomically.
void writeTimeFolder(const std::filesystem::path& timeDir, const ParticleStore& ps,
                     const TextFiles& extra = {});
// The whole content of a text file (FatalError if it cannot be read).
std::string readFileText(const std::filesystem::path& file);
// Writes one file atomically (temporary name then rename).
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);

// Clears what a killed writer left in <caseRoot> and in its processorN/ folders: removes
// .tmp.* entries, and puts a .old.<name>.* folder back as <name> where <name> is missing
// (a writer killed between its two renames), or removes it. Entries of a process that is
// still running on this machine are left alone. Returns how many entries were cleared.
// A solver calls it at start-up, before it writes.
std::size_t removeStaleTemporaries(const std::filesystem::path& caseRoot);

}  // namespace sph
