#pragma once
// Tait equation of state, paper Eq. 10: p = B [(rho/rho0)^gamma - 1], B = c0^2 rho0 / gamma,
// and its inverse rho = rho0 (1 + p/B)^(1/gamma). gamma = 7 takes an exact integer power.
#include <cmath>

namespace sph {

struct TaitEOS {
  double rho0 = 1000, c0 = 1, gamma = 7, B = 1000.0 / 7.0;
  bool gamma7 = true;

  TaitEOS() = default;
  TaitEOS(double rho0_, double c0_, double gamma_)
      : rho0(rho0_), c0(c0_), gamma(gamma_), B(c0_ * c0_ * rho0_ / gamma_), gamma7(gamma_ == 7.0) {}

  double pressure(double rho) const {
    const double s = rho / rho0;
    if (gamma7) {
      const double s2 = s * s;
      return B * (s2 * s2 * s2 * s - 1.0);
    }
    return B * (std::pow(s, gamma) - 1.0);
  }
  double density(double p) const { return rho0 * std::pow(1.0 + p / B, 1.0 / gamma); }
  // Squared speed of sound dp/drho = gamma (B + p) / rho.
  double soundSpeed2(double rho, double p) const { return gamma * (B + p) / rho; }
  // Tait-consistent hydrostatic density at depth (eta0 - z): p = rho0 |g| depth (formulas.md (e)).
  double hydrostaticDensity(double gAbs, double depth) const { return density(rho0 * gAbs * depth); }
};

}  // namespace sph
