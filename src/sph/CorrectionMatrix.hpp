#pragma once
// Inverse of a packed symmetric correction matrix L = -sum_j V_j F r_ij r_ij^T (Eq. 4), shared by
// CSPM and the renormalised density gradient of Antuono's delta-SPH. Packed: 2D (xx, xz, zz),
// 3D (xx, xy, xz, yy, yz, zz). Where L is ill-conditioned (det L <= minDet, or the Frobenius
// condition number |L|_F |L^{-1}|_F > maxCond; it is 2 for L = I in 2D, 3 in 3D) the inverse
// would amplify noise: inv = I and the result is false.
#include <cmath>

namespace sph {

template <int Dim>
bool invertCorrectionMatrix(const double (&L)[Dim == 2 ? 3 : 6], double (&inv)[Dim == 2 ? 3 : 6],
                            double minDet, double maxCond) {
  constexpr int n = Dim == 2 ? 3 : 6;
  double det, norm2 = 0, inorm2 = 0;
  double a[n];
  if constexpr (Dim == 2) {
    const double xx = L[0], xz = L[1], zz = L[2];
    det = xx * zz - xz * xz;
    a[0] = zz, a[1] = -xz, a[2] = xx;  // adjugate
    norm2 = xx * xx + 2 * xz * xz + zz * zz;
    inorm2 = a[0] * a[0] + 2 * a[1] * a[1] + a[2] * a[2];
  } else {
    const double xx = L[0], xy = L[1], xz = L[2], yy = L[3], yz = L[4], zz = L[5];
    a[0] = yy * zz - yz * yz;
    a[1] = xz * yz - xy * zz;
    a[2] = xy * yz - xz * yy;
    a[3] = xx * zz - xz * xz;
    a[4] = xy * xz - xx * yz;
    a[5] = xx * yy - xy * xy;
    det = xx * a[0] + xy * a[1] + xz * a[2];
    norm2 = xx * xx + yy * yy + zz * zz + 2 * (xy * xy + xz * xz + yz * yz);
    inorm2 = a[0] * a[0] + a[3] * a[3] + a[5] * a[5] + 2 * (a[1] * a[1] + a[2] * a[2] + a[4] * a[4]);
  }
  // |L|_F |L^-1|_F = |L|_F |adj L|_F / det.
  const bool ok = det > minDet && std::sqrt(norm2 * inorm2) <= maxCond * det;
  for (int k = 0; k < n; ++k) inv[k] = ok ? a[k] / det : 0.0;
  if (!ok) {
    inv[0] = 1;
    inv[Dim == 2 ? 2 : 3] = 1;
    inv[n - 1] = 1;
  }
  return ok;
}

}  // namespace sph
