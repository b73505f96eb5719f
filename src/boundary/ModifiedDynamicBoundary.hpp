#pragma once
// Modified dynamic boundary (paper §2.3.1, Eq. 13-15): for boundary particle k,
//   p_k = beta p_k,f + (1 - beta) p'_k,                                      (13)
//   p_k,f = sum_j V_j p'_j W_kj / sum_j V_j W_kj   over fluid j,             (14)
//   p'_j = p_j + rho_j g . (r_k - r_j),                                      (15)
// p'_k the EOS pressure of k. At rest (g = -|g| e_z, z_k below z_j) p'_j = p_j + rho_j |g| (z_j - z_k):
// the hydrostatic pressure at k's depth. Without fluid neighbours p_k = p'_k.
#include "sph/ForceModel.hpp"

namespace sph {

template <class T>
struct ModifiedDynamicBoundary {
  static constexpr const char* name = "modifiedDBC";
  static constexpr bool shepard = true;
  double beta;
  explicit ModifiedDynamicBoundary(const PairParams& p) : beta(p.beta) {}
  // p'_j of Eq. 15; gdotr = g . (r_k - r_j).
  T pressureTerm(T pj, T rhoj, T gdotr) const { return pj + rhoj * gdotr; }
  // Eq. 13 from the Shepard sums sum V_j p'_j W and sum V_j W.
  double pressure(double pEos, double sumPW, double sumW) const {
    return sumW > 0 ? beta * (sumPW / sumW) + (1 - beta) * pEos : pEos;
  }
};

}  // namespace sph
