#pragma once
// What a restart needs besides the particles (DESIGN §3), kept in <time>/uniform/time as an
// OpenFOAM-style dictionary: the time and its index, the next time step, and the set-up
// values the scheme derives from (tallest fluid column for c0, the domain box).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/Types.hpp"

namespace sph {

struct RunState {
  double time = 0;
  std::int64_t timeIndex = 0;
  double deltaT = 0;  // the next step's dt (0: not known, take controlDict's deltaT)
  double Hmax = 0;    // tallest fluid column at set-up [m]
  Vec3 domainMin{0, 0, 0}, domainMax{0, 0, 0};
  std::uint64_t removedParticles = 0;  // fluid particles removed outside the domain so far
};

// Relative path inside a time folder.
inline constexpr const char* runStateFile = "uniform/time";

// The dictionary text (values with 17 significant digits so that a restart is exact).
std::string runStateText(const RunState& s, const std::string& timeName);
// Reads <timeDir>/uniform/time; nullopt when the file is absent. FatalIOError on a bad file.
std::optional<RunState> readRunState(const std::filesystem::path& timeDir);

}  // namespace sph
