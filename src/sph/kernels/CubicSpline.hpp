#pragma once
// Cubic spline (Monaghan & Lattanzio 1985), support 2h, q = r/h:
//   W = aD [ (2 - q)^3 / 4 - (1 - q)^3 ] for q < 1, aD (2 - q)^3 / 4 for 1 <= q < 2,
//   aD = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D (formulas.md (f)).
// Written with t2 = max(0, 2 - q), t1 = max(0, 1 - q): W = aD (t2^3/4 - t1^3), branch-free.
// gradFactor(r) = (dW/dr)/r, finite at r = 0 (-3 aD/h^2).
#include <numbers>

namespace sph {

template <int Dim, class T = double>
struct CubicSpline {
  static_assert(Dim == 2 || Dim == 3);
  static constexpr const char* name = "cubicSpline";
  static constexpr double support = 2.0;

  T invH, aD, gradC;

  explicit CubicSpline(double h)
      : invH(T(1.0 / h)),
        aD(T(Dim == 2 ? 10.0 / (7.0 * std::numbers::pi * h * h) : 1.0 / (std::numbers::pi * h * h * h))),
        gradC(T(double(aD) / (h * h))) {}

  T W(T r) const {
    const T q = r * invH;
    T t2 = T(2) - q, t1 = T(1) - q;
    t2 = t2 > T(0) ? t2 : T(0);
    t1 = t1 > T(0) ? t1 : T(0);
    return aD * (T(0.25) * t2 * t2 * t2 - t1 * t1 * t1);
  }
  // (dW/dq)/q: -3 + 2.25 q for q < 1; -0.75 (2 - q)^2 / q for 1 <= q < 2.
  T gradFactor(T r) const {
    const T q = r * invH;
    T t2 = T(2) - q;
    t2 = t2 > T(0) ? t2 : T(0);
    const T qOuter = q > T(1) ? q : T(1);
    const T inner = T(-3) + T(2.25) * q;
    const T outer = T(-0.75) * t2 * t2 / qOuter;
    return gradC * (q < T(1) ? inner : outer);
  }
};

}  // namespace sph
