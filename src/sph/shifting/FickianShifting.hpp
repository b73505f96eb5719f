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
// Interactions::shiftingPass runs it once after the step's last force evaluation, over the
// neighbours that pass stages (gather form, fixed summation order per particle).
#include <algorithm>
#include <cmath>

#include "sph/SimdMath.hpp"

namespace sph {

// grad C_i and div r_i of a particle at (xi, yi, zi) over n staged neighbours: positions in
// the same frame, volumes V_j (padding entries with V_j = 0 add nothing).
template <int Dim, class T, class Kernel>
inline void concentrationGradient(const Kernel& ker, T xi, T yi, T zi, const T* __restrict qx,
                                  const T* __restrict qy, const T* __restrict qz, const T* __restrict qV,
                                  int n, double g[3], double& divr) {
  T gx = 0, gy = 0, gz = 0, div = 0;
#pragma omp simd reduction(+ : gx, gy, gz, div)
  for (int k = 0; k < n; ++k) {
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
  g[0] = double(gx), g[1] = double(gy), g[2] = double(gz), divr = double(div);
}

// The factor k of dr_i/dt = k grad C_i: -A h |u_i| times the free-surface ramp; 0 where
// div r_i <= freeSurface.
inline double shiftFactor(int dim, double coefH, double freeSurface, double divr, double speed) {
  if (divr <= freeSurface) return 0;
  const double ramp = std::min(1.0, (divr - freeSurface) / (dim - freeSurface));
  return -coefH * speed * ramp;
}

}  // namespace sph
