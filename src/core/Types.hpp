#pragma once
// Basic numeric types shared by every part of sphbasin.
#include <Eigen/Core>
#include <cstdint>

namespace sph {

// Working precision of particle fields (DESIGN §3): double unless a float build is chosen.
#ifndef SPH_REAL
#define SPH_REAL double
#endif
using real = SPH_REAL;
using label = std::int64_t;
using Vec3 = Eigen::Vector3d;

// Particle types as stored in the "type" dataset (DESIGN §3).
enum class ParticleType : std::uint8_t { fluid = 0, wall = 1, paddle = 2, structure = 3 };

}  // namespace sph
