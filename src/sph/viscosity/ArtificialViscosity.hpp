#pragma once
// Monaghan artificial viscosity (as DualSPHysics, with c_bar = c0):
//   a_i -= sum_j m_j Pi_ij grad_i W_ij,  Pi_ij = -alpha c0 h mu_ij / rho_bar for u_ij . r_ij < 0,
//   mu_ij = (u_ij . r_ij) / (r^2 + 0.01 h^2), rho_bar = (rho_i + rho_j)/2.
// So a_i += 2 alpha c0 h m_j min(u.r, 0) F r_ij / ((r^2 + eta^2)(rho_i + rho_j)).
#include "sph/ForceModel.hpp"

namespace sph {

template <class T>
struct ArtificialViscosity {
  static constexpr const char* name = "artificial";
  T c;
  explicit ArtificialViscosity(const PairParams& p) : c(T(2 * p.alpha * p.eos.c0 * p.h)) {}
  // Equivalent kinematic viscosity alpha h c0 / (2 (dim + 2)) (Monaghan 2005).
  static double nu(const PairParams& p) { return p.alpha * p.h * p.eos.c0 / (2.0 * (p.dim + 2)); }
  void add(T mj, T F, T /*r2*/, T udotr, T invD, T& /*cu*/, T& cr) const {
    const T ur = udotr < T(0) ? udotr : T(0);
    cr += c * mj * ur * invD * F;
  }
};

}  // namespace sph
