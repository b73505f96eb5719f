#pragma once
// VTK XML output for ParaView: one .vtp per time (binary, appended, all fields) and a .pvd series.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph {

void writeVtp(const std::filesystem::path& file, const ParticleStore& ps);
void writePvd(const std::filesystem::path& file, const std::vector<std::pair<double, std::string>>& series);

}  // namespace sph
