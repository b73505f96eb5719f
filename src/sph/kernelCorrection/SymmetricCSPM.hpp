#pragma once
// CSPM with the pair's mean correction: grad~_i W_ij = (L_i^{-1} + L_j^{-1})/2 grad_i W_ij, with
// L^{-1} = I for boundary particles and on CSPM's fallback (`wallMean no`: a fluid-boundary pair
// uses L_i^{-1}, PairParams::cspmWallMean). The pair terms of Eq. 11-12 stay
// antisymmetric, so linear momentum is conserved (plain CSPM, Eq. 4, does not conserve it);
// exactness for linear fields is kept only where L^{-1} varies slowly. Same thresholds as CSPM.
#include "sph/kernelCorrection/CSPM.hpp"

namespace sph {

struct SymmetricCSPM : CSPM {
  static constexpr const char* name = "symmetricCSPM";
  static constexpr bool symmetric = true;
  using CSPM::CSPM;
};

}  // namespace sph
