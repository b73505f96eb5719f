#pragma once
// Sub-particle-scale (SPS) LES closure, paper Eq. 8-9 (Gotoh et al. 2001; Dalrymple & Rogers
// 2006), per fluid particle from its velocity gradient G_cd = du_c/dx_d:
//   S_cd = (G_cd + G_dc)/2,  |S| = (2 S_cd S_cd)^(1/2),
//   nu_t = [min(Cs dx, kappa l_v)]^2 |S|                      (Eq. 9, Bradbrook et al. 2000)
//   tau_cd / rho = 2 nu_t S_cd - (2/3) k delta_cd             (Eq. 8)
// with l_v the distance to the nearest boundary particle within the support (none: the
// Smagorinsky length Cs dx), and the SPS kinetic energy, which the paper does not specify,
// from Yoshizawa's model as Dalrymple & Rogers: k = C_I dx^2 |S|^2, C_I = 0.0066.
// The momentum term (Eq. 12) is sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad~_i W_ij, so
// the pass stores tau/rho^2, packed symmetric: 2D (xx, xz, zz), 3D (xx, xy, xz, yy, yz, zz).
#include <algorithm>
#include <cmath>

#include "sph/ForceModel.hpp"

namespace sph {

struct SPS {
  static constexpr const char* name = "SPS";
  static constexpr bool active = true;
  double CsDx, kappa, CIdx2;
  explicit SPS(const PairParams& p)
      : CsDx(p.smagorinskyCs * p.dx), kappa(p.vonKarman), CIdx2(p.spsCI * p.dx * p.dx) {}

  // Eq. 9's mixing length for the wall distance l_v.
  double mixingLength(double lv) const { return std::min(CsDx, kappa * lv); }

  // G (row-major Dim x Dim, 2D over (x, z)) and l_v -> tau/rho^2 packed; returns nu_t.
  template <int Dim>
  double stress(const double (&G)[Dim * Dim], double lv, double rho, double (&tau)[Dim == 2 ? 3 : 6]) const {
    double S[Dim][Dim], s2 = 0;
    for (int c = 0; c < Dim; ++c)
      for (int d = 0; d < Dim; ++d) {
        S[c][d] = 0.5 * (G[c * Dim + d] + G[d * Dim + c]);
        s2 += S[c][d] * S[c][d];
      }
    const double absS = std::sqrt(2 * s2);
    const double l = mixingLength(lv);
    const double nuT = l * l * absS;                  // Eq. 9
    const double iso = (2.0 / 3.0) * CIdx2 * 2 * s2;  // (2/3) k, k = C_I dx^2 |S|^2
    const double f = 1.0 / rho;                       // tau/rho -> tau/rho^2
    int k = 0;
    for (int c = 0; c < Dim; ++c)
      for (int d = c; d < Dim; ++d) tau[k++] = f * (2 * nuT * S[c][d] - (c == d ? iso : 0.0));  // Eq. 8
    return nuT;
  }
};

}  // namespace sph
