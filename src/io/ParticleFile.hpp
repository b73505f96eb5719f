#pragma once
// HDF5 particle files exactly as DESIGN §3: datasets at the root (position N×3 float64,
// velocity N×3 real, density/pressure/mass N real, id uint64, type uint8, group uint16),
// optional fields N real, and root attributes time, timeIndex, dimension, dx, h, groupNames,
// formatVersion. Beside each file an XDMF side-car lets ParaView open it directly.
#include <filesystem>

#include "particles/ParticleStore.hpp"

namespace sph {

inline constexpr int particleFormatVersion = 1;

void writeParticleFile(const std::filesystem::path& h5, const ParticleStore& ps);
ParticleStore readParticleFile(const std::filesystem::path& h5);

// particles.xmf beside particles.h5 (references the .h5 by its file name).
void writeXdmf(const std::filesystem::path& xmf, const std::string& h5Name, const ParticleStore& ps);
// <case>/particles.xmf: temporal collection of every time folder's particles.h5.
void writeTemporalXdmf(const std::filesystem::path& caseRoot);

}  // namespace sph
