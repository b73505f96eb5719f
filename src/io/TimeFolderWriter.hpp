#pragma once
// Atomic time-folder writes (DESIGN §3): everything goes into a temporary folder beside the
// target, which is renamed when complete, so an interrupted run never leaves a half-written
// time folder. Extra text files (restart state: uniform/time, wave-maker state, ...) travel
// in the same folder.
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
// Writes one file atomically (temporary name then rename).
void writeFileAtomic(const std::filesystem::path& file, const std::string& content);

}  // namespace sph
