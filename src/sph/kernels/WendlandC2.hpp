#pragma once
// Wendland C2 kernel, support 2h (paper Eq. 5; formulas.md (f)):
//   W = aD (1 - q/2)^4 (2q + 1), aD = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.
// gradFactor(r) = (dW/dr)/r = -5 aD (1 - q/2)^3 / h^2, so grad_i W_ij = gradFactor (r_i - r_j).
// Branch-free: (1 - q/2) is clamped at 0, so both vanish for q >= 2 (vectorises).
#include <numbers>

namespace sph {

template <int Dim, class T = double>
struct WendlandC2 {
  static_assert(Dim == 2 || Dim == 3);
  static constexpr const char* name = "WendlandC2";
  static constexpr double support = 2.0;  // in units of h

  T halfInvH, aD, gradC;

  explicit WendlandC2(double h)
      : halfInvH(T(0.5 / h)),
        aD(T(Dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                      : 21.0 / (16.0 * std::numbers::pi * h * h * h))),
        gradC(T(-5.0 * double(aD) / (h * h))) {}

  T W(T r) const {
    const T hq = r * halfInvH;  // q/2
    T t = T(1) - hq;
    t = t > T(0) ? t : T(0);
    const T t2 = t * t;
    return aD * t2 * t2 * (T(4) * hq + T(1));
  }
  T gradFactor(T r) const {
    T t = T(1) - r * halfInvH;
    t = t > T(0) ? t : T(0);
    return gradC * t * t * t;
  }
};

}  // namespace sph
