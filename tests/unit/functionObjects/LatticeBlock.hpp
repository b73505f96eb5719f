#pragma once
// Fluid on a square lattice for the function-object tests: points min + dx/2 + i dx inside a
// box (2D: x–z plane, y = 0), V = dx^dim exactly (rho = rho0, m = rho0 dx^dim).
#include <cmath>
#include <functional>

#include "../core/TempCase.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "particles/ParticleStore.hpp"

namespace sph::test {

// Adds the lattice points of [min, max] for which keep(x, y, z) holds (all by default).
inline void addBlock(ParticleStore& ps, const Vec3& min, const Vec3& max, double dx, int dim,
                     const std::function<bool(double, double, double)>& keep = nullptr,
                     ParticleType type = ParticleType::fluid) {
  const double rho0 = 1000, m = rho0 * std::pow(dx, dim);
  const long nx = std::lround((max.x() - min.x()) / dx), nz = std::lround((max.z() - min.z()) / dx);
  const long ny = dim == 3 ? std::lround((max.y() - min.y()) / dx) : 1;
  ps.dimension = dim;
  ps.dx = dx;
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const double x = min.x() + (i + 0.5) * dx, y = dim == 3 ? min.y() + (j + 0.5) * dx : 0.0,
                     z = min.z() + (k + 0.5) * dx;
        if (keep && !keep(x, y, z)) continue;
        ps.push_back(x, y, z, 0, 0, 0, rho0, 0, m, ps.size(), type, 0);
      }
}

// The context a function object under test gets: output below the temporary case, time 0.
inline FunctionObjectContext context(const TempCase& tc, int dim, double h) {
  FunctionObjectContext ctx;
  ctx.caseRoot = tc.dir();
  ctx.startTimeName.assign(1, '0');  // (assign: g++ 12 -Wrestrict misfires on = "0" here)
  ctx.h = h;
  ctx.dimension = dim;
  return ctx;
}

}  // namespace sph::test
