#pragma once
// VTK XML output for ParaView: one .vtp per time (binary, appended, all fields) and a .pvd series.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph {

// Points with one vertex cell each; point data velocity (3 components), density, pressure, mass,
// id (uint64), type (uint8), group (uint16) and every optional field; field data TimeValue.
// Raw appended binary, written under a temporary name and renamed.
void writeVtp(const std::filesystem::path& file, const ParticleStore& ps);
// ParaView collection of (time, file relative to the .pvd) pairs, written atomically.
void writePvd(const std::filesystem::path& file, const std::vector<std::pair<double, std::string>>& series);
// The (time, file) pairs of a .pvd that writePvd wrote.
std::vector<std::pair<double, std::string>> readPvd(const std::filesystem::path& file);

}  // namespace sph
