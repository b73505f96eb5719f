#pragma once
// Laminar viscosity, paper Eq. 12 (Lo & Shao form), psi = 0.1 h:
//   a_i += sum_j 4 nu0 m_j (r_ij . grad_i W_ij) u_ij / ((rho_i + rho_j)(|r_ij|^2 + psi^2)).
// With grad_i W_ij = F r_ij: r_ij . grad_i W_ij = F r^2.
#include "sph/ForceModel.hpp"

namespace sph {

template <class T>
struct LaminarViscosity {
  static constexpr const char* name = "laminar";
  T c4nu;
  explicit LaminarViscosity(const PairParams& p) : c4nu(T(4 * p.nu0)) {}
  // Largest kinematic viscosity it applies (for the viscous time-step limit).
  static double nu(const PairParams& p) { return p.nu0; }
  // a_i += cu u_ij + cr r_ij; invD = 1/((r^2 + psi^2)(rho_i + rho_j)), F = gradFactor.
  void add(T mj, T F, T r2, T /*udotr*/, T invD, T& cu, T& /*cr*/) const { cu += c4nu * mj * F * r2 * invD; }
};

}  // namespace sph
