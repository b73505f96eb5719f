#pragma once
// delta-SPH of Fourtakas et al. (2019): Molteni-Colagrossi with the hydrostatic part of the
// density difference removed, rho_j - rho_i -> rho_j - rho_i - rho^H_ji. The hydrostatic
// pressure difference is p^H_j - p_i = rho0 g . (r_j - r_i); through the Tait EOS about
// rho_i, rho^H_ji = (p^H_j - p_i) / c_i^2 with c_i^2 = dp/drho = gamma (B + p_i) / rho_i
// (exact to O((dp/B)^2), dp <= 2 h rho0 |g|). Over fluid neighbours.
#include "sph/ForceModel.hpp"

namespace sph {

template <class T>
struct Fourtakas {
  static constexpr const char* name = "Fourtakas";
  static constexpr bool active = true;
  static constexpr bool hydrostatic = true, gradient = false;  // lin = K_i g . r_ij
  T coef;
  double rho0, gamma, B;
  explicit Fourtakas(const PairParams& p)
      : coef(T(-2 * p.delta * p.h * p.eos.c0)), rho0(p.eos.rho0), gamma(p.eos.gamma), B(p.eos.B) {}
  T coefficient() const { return coef; }
  // K_i = rho0 / c_i^2, so rho^H_ji = -K_i g . r_ij.
  T hydrostaticFactor(double rhoi, double pi) const { return T(rho0 * rhoi / (gamma * (B + pi))); }
  T term(T rhoi, T rhoj, T Vj, T fluidj, T F, T r2invR, T lin) const {
    return (rhoj - rhoi + lin) * F * r2invR * Vj * fluidj;
  }
};

}  // namespace sph
