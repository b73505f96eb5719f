#pragma once
// delta-SPH density diffusion of Molteni & Colagrossi (2009), over fluid neighbours:
//   D_i = 2 delta h c0 sum_j (rho_j - rho_i) (r_ji . grad_i W_ij) V_j / (r^2 + eta^2),
// eta^2 = 0.01 h^2. With grad_i W_ij = F r_ij, r_ji . grad_i W_ij = -F r^2 >= 0: diffusive.
// term() returns the sum's summand without the constant; D_i = coefficient() * sum. `lin` is
// the part of rho_j - rho_i that a model removes (Fourtakas: hydrostatic; Antuono: linear); 0 here.
#include "sph/ForceModel.hpp"

namespace sph {

template <class T>
struct MolteniColagrossi {
  static constexpr const char* name = "MolteniColagrossi";
  static constexpr bool active = true;
  static constexpr bool hydrostatic = false, gradient = false;
  T coef;
  explicit MolteniColagrossi(const PairParams& p) : coef(T(-2 * p.delta * p.h * p.eos.c0)) {}
  T coefficient() const { return coef; }
  T hydrostaticFactor(double, double) const { return T(0); }
  // fluidj: 1 for a fluid neighbour, 0 otherwise.
  T term(T rhoi, T rhoj, T Vj, T fluidj, T F, T r2invR, T /*lin*/) const {
    return (rhoj - rhoi) * F * r2invR * Vj * fluidj;
  }
};

}  // namespace sph
