#pragma once
// Periodic lateral boundaries (paper §2.3.4; DESIGN §4): in the directions named by
// constant/sphProperties' `periodic (y);` the domain box of setupDict is one period. Particles
// that leave through one face come back through the other, and the particles near a face are
// seen across it as ghost images (shifted by the period) in the halo, so the pair loop and
// the neighbour search need no special case, and the same code works across processes.
// Lay the lattice so that the spacing across the face is dx: particles at (i + 1/2) dx from
// the domain's min in a box whose width is a whole number of dx.
#include <array>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Types.hpp"

namespace sph {

struct Periodicity {
  std::array<bool, 3> on{false, false, false};
  Vec3 lower{0, 0, 0}, upper{0, 0, 0};  // one period in each periodic direction

  bool any() const { return on[0] || on[1] || on[2]; }
  // Puts a point back into [lower, upper) in the periodic directions.
  void wrap(double& x, double& y, double& z) const;
  // Image shifts: every combination of -L, 0, +L over the periodic directions, zero first.
  std::vector<Vec3> shifts() const;
};

// `periodic (x y);` of sphProperties (default: none); in 2D only x may be periodic.
Periodicity readPeriodicity(const Dictionary& sphProperties, int dimension, const Vec3& domainMin,
                            const Vec3& domainMax);

}  // namespace sph
