#pragma once
// Shared by the scheme's unit tests: a thread-count scope, the plain inviscid settings the
// model tests start from, and a fluid lattice with a prescribed velocity field.
#include <omp.h>

#include <cstdint>

#include "sph/Scheme.hpp"

namespace sph::test {

struct ScopedThreads {
  int saved = omp_get_max_threads();
  explicit ScopedThreads(int n) { omp_set_num_threads(n); }
  ~ScopedThreads() { omp_set_num_threads(saved); }
};

// Laminar (nu 0), no gravity, double precision, c0 = 20 m/s.
inline SchemeSettings plainSettings(int dim, double dx) {
  SchemeSettings s;
  s.dimension = dim;
  s.dx = dx;
  s.c0 = 20;
  s.gravity = {0, 0, 0};
  s.nu0 = 0;
  s.viscosity = ViscosityType::laminar;
  s.precision = PairPrecision::double_;
  return s;
}

// Fluid lattice nx^dim (2D: x-z) at spacing dx from the origin, velocity u(r) (u[1] kept 0 in 2D).
template <class Velocity>
ParticleStore fluidLattice(int dim, int nx, double dx, double rho0, const Velocity& velocity) {
  ParticleStore ps;
  std::uint64_t id = 0;
  const double m = dim == 2 ? rho0 * dx * dx : rho0 * dx * dx * dx;
  for (int k = 0; k < nx; ++k)
    for (int j = 0; j < (dim == 3 ? nx : 1); ++j)
      for (int i = 0; i < nx; ++i) {
        const double r[3] = {i * dx, dim == 3 ? j * dx : 0.0, k * dx};
        double u[3] = {0, 0, 0};
        velocity(r, u);
        if (dim == 2) u[1] = 0;
        ps.push_back(r[0], r[1], r[2], real(u[0]), real(u[1]), real(u[2]), rho0, 0, m, id++,
                     ParticleType::fluid, 0);
      }
  return ps;
}

}  // namespace sph::test
