#pragma once
// Visits the points (i + 1/2)·dx + shift of the global lattice within [lo, hi] (2D: y = 0).
#include <cmath>

#include "core/Types.hpp"

namespace sph {

template <class F>
void forLatticePoints(const Vec3& lo, const Vec3& hi, double dx, int dimension, double shift, F&& f) {
  long first[3], last[3];
  for (int a = 0; a < 3; ++a) {
    first[a] = static_cast<long>(std::ceil((lo[a] - shift) / dx - 0.5 - 1e-9));
    last[a] = static_cast<long>(std::floor((hi[a] - shift) / dx - 0.5 + 1e-9));
  }
  if (dimension == 2) first[1] = last[1] = 0;
  for (long k = first[2]; k <= last[2]; ++k)
    for (long j = first[1]; j <= last[1]; ++j)
      for (long i = first[0]; i <= last[0]; ++i)
        f(Vec3((i + 0.5) * dx + shift, dimension == 2 ? 0.0 : (j + 0.5) * dx + shift,
               (k + 0.5) * dx + shift));
}

}  // namespace sph
