#pragma once
// Fickian particle shifting (Lind et al. 2012, J. Comput. Phys. 231, 1499; the coefficient of
// Skillen et al. 2013, Comput. Methods Appl. Mech. Eng. 265, 163). Each fluid particle moves
// at the end of a step by
//   dr_i = -A h |u_i| dt grad C_i,   grad C_i = sum_j V_j grad_i W_ij   (every neighbour, walls too),
// away from where particles crowd, which evens out the disorder that waves leave behind.
// Under the free surface grad C is the kernel's truncation, not disorder, so the shift is scaled
// by (div r_i - t) / (d - t), clipped to [0, 1], with
//   div r_i = -sum_j V_j r_ij . grad_i W_ij   (d = 2 in a full 2D support, 3 in 3D)
// and t = `freeSurface` (DualSPHysics's thresholds and ramp: 1.5 in 2D, 2.75 in 3D); the
// integrator caps the shift at 0.1 dx per step (DualSPHysics's limit). The state moves with the
// particle uncorrected (no Taylor correction of rho, u), as in DualSPHysics's WCSPH shifting.
//
// One pass after the step's last force evaluation, on the same neighbours and ghosts: gather
// form, fixed summation order per particle (independent of the thread count).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sph/AlignedAllocator.hpp"
#include "sph/CellList.hpp"
#include "sph/ForceModel.hpp"
#include "sph/SimdMath.hpp"

namespace sph {

// Writes rates.sx/sy/sz = dr_i/dt for owned fluid particles (0 elsewhere).
template <int Dim, class T, class Kernel>
void fickianShifting(const ParticleStore& ps, const CellList& cells, const real* V, const Kernel& ker,
                     const PairParams& prm, Rates& rates) {
  const std::size_t n = ps.size();
  rates.sx.assign(n, real(0));
  rates.sy.assign(n, real(0));
  rates.sz.assign(n, real(0));
  const auto& occ = cells.occupiedCells();
  const std::uint8_t* type = ps.type.data();
  const double *px = ps.x.data(), *py = ps.y.data(), *pz = ps.z.data();
  const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data();
  const double coef = prm.shiftingCoefficient * prm.h, surface = prm.shiftingFreeSurface;
  constexpr int kLanes = int(64 / sizeof(T));
#pragma omp parallel
  {
    AlignedVector<T> sx, sy, sz, sV;
#pragma omp for schedule(dynamic, 8)
    for (std::size_t ci = 0; ci < occ.size(); ++ci) {
      const std::uint32_t cell = occ[ci];
      const std::uint32_t b = cells.begin(cell), e = cells.end(cell);
      bool any = false;
      for (std::uint32_t i = b; i < e; ++i) any |= type[i] == 0;
      if (!any) continue;
      const auto c = cells.centre(cell);
      std::size_t total = 0;
      cells.forEachRange(cell, [&](std::uint32_t rb, std::uint32_t re) { total += re - rb; });
      const std::size_t cap = total + std::size_t(kLanes);
      if (sx.size() < cap)
        for (auto* v : {&sx, &sy, &sz, &sV}) v->resize(cap + cap / 2);
      int m = 0;
      cells.forEachRange(cell, [&](std::uint32_t rb, std::uint32_t re) {
        for (std::uint32_t j = rb; j < re; ++j, ++m) {
          sx[std::size_t(m)] = T(px[j] - c[0]);
          sy[std::size_t(m)] = T(py[j] - c[1]);
          sz[std::size_t(m)] = T(pz[j] - c[2]);
          sV[std::size_t(m)] = T(V[j]);
        }
      });
      for (; m % kLanes; ++m) {  // far-away dummies: whole vectors, no remainder
        sx[std::size_t(m)] = T(1e15);
        sy[std::size_t(m)] = sz[std::size_t(m)] = sV[std::size_t(m)] = T(0);
      }
      const T* __restrict qx = sx.data(), * __restrict qy = sy.data(), * __restrict qz = sz.data();
      const T* __restrict qV = sV.data();
      for (std::uint32_t i = b; i < e; ++i) {
        if (type[i] != 0) continue;
        const T xi = T(px[i] - c[0]), yi = T(py[i] - c[1]), zi = T(pz[i] - c[2]);
        T gx = 0, gy = 0, gz = 0, div = 0;
#pragma omp simd reduction(+ : gx, gy, gz, div)
        for (int k = 0; k < m; ++k) {
          const T drx = xi - qx[k], drz = zi - qz[k];
          T r2 = drx * drx + drz * drz, dry = 0;
          if constexpr (Dim == 3) {
            dry = yi - qy[k];
            r2 += dry * dry;
          }
          const T w = qV[k] * ker.gradFactor(simdSqrt(r2));  // V_j F, grad_i W_ij = F r_ij
          gx += w * drx;
          gz += w * drz;
          if constexpr (Dim == 3) gy += w * dry;
          div -= w * r2;
        }
        if (double(div) <= surface) continue;
        const double ramp = std::min(1.0, (double(div) - surface) / (Dim - surface));
        const double u = std::sqrt(double(vx[i]) * vx[i] + double(vy[i]) * vy[i] + double(vz[i]) * vz[i]);
        const double k = -coef * u * ramp;
        rates.sx[i] = real(k * double(gx));
        rates.sz[i] = real(k * double(gz));
        if constexpr (Dim == 3) rates.sy[i] = real(k * double(gy));
      }
    }
  }
}

}  // namespace sph
