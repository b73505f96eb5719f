#pragma once
// No kernel correction: the pair terms use grad_i W_ij as it is (Eq. 11-12 with the plain
// kernel gradient). Adds no pass, no field and no work to the pair loop.
#include "sph/ForceModel.hpp"

namespace sph {

struct NoKernelCorrection {
  static constexpr const char* name = "none";
  static constexpr bool active = false;
  static constexpr bool symmetric = false;
  explicit NoKernelCorrection(const PairParams&) {}
};

}  // namespace sph
