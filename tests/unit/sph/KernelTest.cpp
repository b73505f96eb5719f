// Kernels (paper Eq. 5; formulas.md (f)): values against the formulas written out here,
// normalisation by quadrature, gradFactor = (dW/dr)/r by finite differences, compact support,
// gradient antisymmetry.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "sph/kernels/CubicSpline.hpp"
#include "sph/kernels/WendlandC2.hpp"

using namespace sph;

namespace {
constexpr double pi = std::numbers::pi;

// Independent reference W(q) h^Dim, from formulas.md (f).
double wendlandRef(int dim, double q) {
  if (q >= 2) return 0;
  const double a = dim == 2 ? 7.0 / (4 * pi) : 21.0 / (16 * pi);
  return a * std::pow(1 - q / 2, 4) * (2 * q + 1);
}
double cubicRef(int dim, double q) {
  const double a = dim == 2 ? 10.0 / (7 * pi) : 1.0 / pi;
  if (q < 1) return a * (1 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2) return a * 0.25 * std::pow(2 - q, 3);
  return 0;
}

template <int D>
struct Wend {
  static constexpr int dim = D;
  static constexpr const char* name = WendlandC2<D>::name;
  static double ref(double q) { return wendlandRef(D, q); }
  template <class T>
  using Of = WendlandC2<D, T>;
};
template <int D>
struct Cubic {
  static constexpr int dim = D;
  static constexpr const char* name = CubicSpline<D>::name;
  static double ref(double q) { return cubicRef(D, q); }
  template <class T>
  using Of = CubicSpline<D, T>;
};

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<Wend<2>, Wend<3>, Cubic<2>, Cubic<3>>;
class KernelNames {
 public:
  template <class K>
  static std::string GetName(int) {
    return std::string(K::name) + std::to_string(K::dim) + "D";
  }
};
TYPED_TEST_SUITE(KernelTest, Kernels, KernelNames);

constexpr double h = 0.0137;  // not a round number on purpose
}  // namespace

// W agrees with the formula of formulas.md (f) (independent constants and form).
TYPED_TEST(KernelTest, ValuesMatchFormula) {
  const typename TypeParam::template Of<double> k(h);
  const double hd = std::pow(h, TypeParam::dim);
  for (int i = 0; i <= 400; ++i) {
    const double q = 2.2 * i / 400.0;
    const double ref = TypeParam::ref(q) / hd;
    EXPECT_NEAR(k.W(q * h), ref, 1e-13 * k.W(0)) << "q = " << q;
  }
}

// int W dV = 1 over the support: 2 pi r dr (2D), 4 pi r^2 dr (3D); composite Simpson with the
// cubic spline's break at q = 1 on a node.
TYPED_TEST(KernelTest, Normalisation) {
  const typename TypeParam::template Of<double> k(h);
  const int n = 20000;  // even
  const double dr = 2 * h / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double shell = TypeParam::dim == 2 ? 2 * pi * r : 4 * pi * r * r;
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * shell * k.W(r);
  }
  sum *= dr / 3;
  EXPECT_NEAR(sum, 1.0, 1e-6);
}

// gradFactor(r) = (dW/dr)/r: central differences, error O(eps^2) + round-off.
TYPED_TEST(KernelTest, GradFactorIsDerivativeOverR) {
  const typename TypeParam::template Of<double> k(h);
  const double eps = 1e-5 * h;
  const double scale = std::abs(k.gradFactor(0)) * h;  // |dW/dr| scale
  for (int i = 1; i < 200; ++i) {
    const double r = 2 * h * i / 200.0;
    const double fd = (k.W(r + eps) - k.W(r - eps)) / (2 * eps);
    EXPECT_NEAR(k.gradFactor(r) * r, fd, 1e-7 * scale) << "q = " << r / h;
    EXPECT_LT(k.gradFactor(r), 0.0) << "W must decrease in the support, q = " << r / h;
  }
  // r -> 0: (dW/dr)/r -> W''(0) = 2 (W(r) - W(0)) / r^2 + O(r).
  const double r = 1e-4 * h;
  const double limit = 2 * (k.W(r) - k.W(0)) / (r * r);
  EXPECT_TRUE(std::isfinite(k.gradFactor(0)));
  EXPECT_NEAR(k.gradFactor(0), limit, 1e-3 * std::abs(limit));
}

// Compact support 2h, in both precisions (the pair loop pads with dummies at 1e6 h).
TYPED_TEST(KernelTest, VanishesOutsideSupport) {
  const typename TypeParam::template Of<double> kd(0.0625);  // dyadic: q = 2 is exact
  EXPECT_EQ(kd.W(0.125), 0.0);
  EXPECT_EQ(kd.gradFactor(0.125), 0.0);
  const typename TypeParam::template Of<double> k(h);
  const typename TypeParam::template Of<float> kf(h);
  for (double q : {2.0 * (1 + 1e-6), 2.001, 2.5, 3.0, 10.0, 1e6}) {
    EXPECT_EQ(k.W(q * h), 0.0) << q;
    EXPECT_EQ(k.gradFactor(q * h), 0.0) << q;
    EXPECT_EQ(kf.W(float(q * h)), 0.0f) << q;
    EXPECT_EQ(kf.gradFactor(float(q * h)), 0.0f) << q;
  }
  // Just inside, W and its gradient are still positive / negative.
  EXPECT_GT(k.W(1.99 * h), 0.0);
  EXPECT_LT(k.gradFactor(1.99 * h), 0.0);
}

// grad_i W_ij = gradFactor(|r_ij|) r_ij = -grad_j W_ji; float agrees with double.
TYPED_TEST(KernelTest, GradientAntisymmetry) {
  const typename TypeParam::template Of<double> k(h);
  const typename TypeParam::template Of<float> kf(h);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5 * h, 1.5 * h);
  const double gradScale = std::abs(k.gradFactor(0)) * h;
  for (int n = 0; n < 1000; ++n) {
    std::array<double, 3> ri{u(rng), u(rng), u(rng)}, rj{u(rng), u(rng), u(rng)};
    if (TypeParam::dim == 2) ri[1] = rj[1] = 0;
    std::array<double, 3> rij, rji;
    for (int d = 0; d < 3; ++d) rij[d] = ri[d] - rj[d], rji[d] = rj[d] - ri[d];
    const double dij = std::sqrt(rij[0] * rij[0] + rij[1] * rij[1] + rij[2] * rij[2]);
    const double dji = std::sqrt(rji[0] * rji[0] + rji[1] * rji[1] + rji[2] * rji[2]);
    const double fij = k.gradFactor(dij), fji = k.gradFactor(dji);
    // Equal up to round-off only: GCC contracts 1 - q/2 into an FMA at some inlined call sites
    // and not at others, which near q = 2 (cancellation) moves gradFactor by ~100 ulp.
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(fij * rij[d], -(fji * rji[d]), 1e-14 * gradScale);
    EXPECT_NEAR(double(kf.gradFactor(float(dij))), fij, 1e-5 * std::abs(k.gradFactor(0)));
    EXPECT_NEAR(double(kf.W(float(dij))), k.W(dij), 1e-5 * k.W(0));
  }
}
