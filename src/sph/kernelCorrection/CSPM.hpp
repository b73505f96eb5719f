#pragma once
// CSPM kernel-gradient correction (Chen et al. 1999), paper Eq. 4:
//   grad~_i W_ij = L_i^{-1} grad_i W_ij,  L_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij.
// With grad_i W_ij = F r_ij, L_i = -sum_j V_j F r_ij r_ij^T is symmetric (and positive
// semi-definite: F <= 0), so it is kept packed: 2D (xx, xz, zz), 3D (xx, xy, xz, yy, yz, zz).
// The corrected gradient of a linear field is exact: sum_j V_j (phi_j - phi_i) grad~_i W_ij =
// L_i^{-1} L_i grad phi.
//
// Fallback: where L_i is ill-conditioned (the free-surface layer, a splash, few neighbours) its
// inverse would amplify noise, so the uncorrected gradient is used (L_i^{-1} = I) when
// det L_i <= minDeterminant (0.5) or the Frobenius condition number |L_i|_F |L_i^{-1}|_F >
// maxCondition (25; it is 2 for L = I in 2D, 3 in 3D). Counted per evaluation. On a lattice
// (Wendland C2, h = 1.5 dx) det L is 0.37 (2D) / 0.28 (3D) in the surface row and 0.82 / 0.83
// one row below, so the default corrects all but the surface layer: correcting it too (a
// threshold of 0.05 or 0.3) made the damBreak2D front blow up its densities (to 713-1197 kg/m3 at
// t = 0.3 s, docs/models.md).
// Eq. 3 (the Shepard-corrected kernel) is not needed: W itself enters only the modified DBC
// (Eq. 14), which is already normalised.
#include "sph/CorrectionMatrix.hpp"
#include "sph/ForceModel.hpp"

namespace sph {

struct CSPM {
  static constexpr const char* name = "CSPM";
  static constexpr bool active = true;
  static constexpr bool symmetric = false;  // grad~_i W_ij = L_i^{-1} grad_i W_ij
  double minDet, maxCond;
  explicit CSPM(const PairParams& p) : minDet(p.cspmMinDeterminant), maxCond(p.cspmMaxCondition) {}

  // Packed symmetric L -> L^{-1}; false (and inv = I) when the fallback applies.
  template <int Dim>
  bool invert(const double (&L)[Dim == 2 ? 3 : 6], double (&inv)[Dim == 2 ? 3 : 6]) const {
    return invertCorrectionMatrix<Dim>(L, inv, minDet, maxCond);
  }
};

}  // namespace sph
