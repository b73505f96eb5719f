#pragma once
// No density diffusion: the continuity equation is Eq. 11 alone.
#include "sph/ForceModel.hpp"

namespace sph {

template <class T>
struct NoDensityDiffusion {
  static constexpr const char* name = "none";
  static constexpr bool active = false;
  static constexpr bool hydrostatic = false, gradient = false;
  explicit NoDensityDiffusion(const PairParams&) {}
  T coefficient() const { return T(0); }
  T hydrostaticFactor(double, double) const { return T(0); }
  T term(T, T, T, T, T, T, T) const { return T(0); }
};

}  // namespace sph
