#pragma once
// A relaxed start beside a curved body (setupDict entry's `relaxFluid { band; iterations; }`):
// the lattice cut by a curved face leaves an uneven gap that in still water drives a flow up
// the face (about 0.1 m/s beside verticalCylinder3D's pile, docs/validation.md, session 29).
// Before the run the chosen fluid is moved down the gradient of the kernel sum,
//   dr_i = -1/2 h^2 sum_j V_j grad_i W_ij   (Fickian shifting, Lind et al. 2012, as a pseudo-time
//                                            iteration; every neighbour, boundary too),
// capped at 0.02 dx a move, the others fixed (Jacobi: each move from the last positions, so the
// result does not depend on the thread count). A move is held at the point's `zMax` and refused
// that would put it where `allowed` says no (inside a solid body) or closer than `minWall` to a
// boundary particle. A fluid point given a free surface above it sees its mirror image there
// (z' = 2 z_s - z, dropped where `allowed` says no), so the water's top relaxes as its interior
// does instead of spreading upward.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace sph {

struct RelaxationPoints {
  std::vector<Vec3> p;
  std::vector<double> volume;      // V_j in dx^dim
  std::vector<std::uint8_t> kind;  // 0: fixed fluid, 1: moves, 2: boundary (fixed)
  std::vector<double> zMax;        // the highest a moving point may go (others: unused)
  std::vector<double> surface;     // fluid: the free surface it is mirrored in (NaN: none); may be empty
};

struct RelaxationSettings {
  double dx = 0, h = 0;
  int dimension = 3;
  std::string kernel = "WendlandC2";  // or cubicSpline (sphProperties' `kernel`)
  int iterations = 300;
  double minWall = 0;  // [m]
  std::function<bool(const Vec3&)> allowed = [](const Vec3&) { return true; };
};

struct RelaxationResult {
  std::size_t moved = 0;           // points that moved
  double before = 0, after = 0;    // mean h |sum_j V_j grad W_ij| over the moving points
  double largestDisplacement = 0;  // [dx]
};

RelaxationResult relaxPoints(RelaxationPoints& pts, const RelaxationSettings& s);

}  // namespace sph
