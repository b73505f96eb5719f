#pragma once
// HDF5 particle files exactly as DESIGN §3: datasets at the root (position N×3 float64,
// velocity N×3 real, density/pressure/mass N real, id uint64, type uint8, group uint16),
// optional fields N real, and root attributes time, timeIndex, dimension, dx, h, groupNames,
// formatVersion. Beside each file an XDMF side-car lets ParaView open it directly.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "particles/ParticleStore.hpp"

namespace sph {

inline constexpr int particleFormatVersion = 1;

void writeParticleFile(const std::filesystem::path& h5, const ParticleStore& ps);
ParticleStore readParticleFile(const std::filesystem::path& h5);

// What a particle file holds, read from its attributes and dataset shapes only (no particle data).
struct ParticleFileInfo {
  std::size_t size = 0;  // number of particles
  double time = 0;
  std::int64_t timeIndex = 0;
  int dimension = 3;
  int formatVersion = 0;
  int realPrecision = 8;            // bytes per value of the real datasets (velocity, density, ...)
  std::vector<std::string> fields;  // optional fields, sorted by name
};
ParticleFileInfo readParticleFileInfo(const std::filesystem::path& h5);

// Names of the standard datasets; an optional field may not take one of them.
bool isStandardParticleDataset(const std::string& name);

// particles.xmf beside particles.h5 (references the .h5 by its file name).
void writeXdmf(const std::filesystem::path& xmf, const std::string& h5Name, const ParticleStore& ps);
// <case>/particles.xmf: temporal collection of every time folder's particles.h5.
void writeTemporalXdmf(const std::filesystem::path& caseRoot);

}  // namespace sph
