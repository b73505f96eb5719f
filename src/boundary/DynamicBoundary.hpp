#pragma once
// Dynamic boundary condition (DBC, Crespo et al. 2007; paper §2.3.1): boundary particles
// (types 1-3) follow continuity (from fluid neighbours) and the equation of state, not the
// momentum equation. Their pressure is the EOS pressure.
#include "sph/ForceModel.hpp"

namespace sph {

template <class T>
struct DynamicBoundary {
  static constexpr const char* name = "DBC";
  static constexpr bool shepard = false;
  explicit DynamicBoundary(const PairParams&) {}
  T pressureTerm(T, T, T) const { return T(0); }
  double pressure(double pEos, double, double) const { return pEos; }
};

}  // namespace sph
