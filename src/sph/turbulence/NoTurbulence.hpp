#pragma once
// No turbulence closure: Eq. 12 without its tau term. Adds no pass, no field and no work.
#include "sph/ForceModel.hpp"

namespace sph {

struct NoTurbulence {
  static constexpr const char* name = "none";
  static constexpr bool active = false;
  explicit NoTurbulence(const PairParams&) {}
};

}  // namespace sph
