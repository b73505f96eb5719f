#pragma once
// delta-SPH of Antuono et al. (2010, 2012; Marrone et al. 2011): Molteni-Colagrossi with the
// linear part of the density difference removed through the renormalised density gradient,
//   rho_j - rho_i -> rho_j - rho_i - 1/2 (<grad rho>^L_i + <grad rho>^L_j) . (r_j - r_i),
//   <grad rho>^L_i = L_i^{-1} sum_j (rho_j - rho_i) grad_i W_ij V_j,
// L_i of Eq. 4, both sums over fluid neighbours. A density field that is linear over the
// support (hydrostatic, and a wave's pressure over 2h) is not diffused, also where the support
// is truncated (free surface, walls), where Molteni-Colagrossi diffuses the dynamic pressure of
// waves and damps them. Fallback as CSPM (CorrectionMatrix.hpp), with a looser determinant
// limit since only the diffusion uses this inverse (the corner of a 3D block has det L ~ 0.05):
// det L <= 0.01 or condition > 25 (a splash, a lone particle) keeps the plain gradient sum.
#include "sph/ForceModel.hpp"

namespace sph {

template <class T>
struct Antuono {
  static constexpr const char* name = "Antuono";
  static constexpr bool active = true;
  static constexpr bool hydrostatic = false, gradient = true;  // lin = 1/2 (G_i + G_j) . r_ij
  static constexpr double minDeterminant = 0.01, maxCondition = 25;
  T coef;
  explicit Antuono(const PairParams& p) : coef(T(-2 * p.delta * p.h * p.eos.c0)) {}
  T coefficient() const { return coef; }
  T hydrostaticFactor(double, double) const { return T(0); }
  T term(T rhoi, T rhoj, T Vj, T fluidj, T F, T r2invR, T lin) const {
    return (rhoj - rhoi + lin) * F * r2invR * Vj * fluidj;
  }
};

}  // namespace sph
