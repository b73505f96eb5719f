// Linear dispersion omega^2 = g k tanh kd solved by Newton (formulas.md (a)): the check value,
// the residual, and the deep- and shallow-water limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Error.hpp"
#include "waves/Dispersion.hpp"

using namespace sph::waves;

namespace {
constexpr double pi = std::numbers::pi, g = 9.81;
}

// formulas.md (a): T = 2 s, d = 0.66 m -> k = 1.388958 rad/m, L = 4.52367 m.
TEST(Dispersion, CheckValue) {
  EXPECT_NEAR(wavenumberFromPeriod(2.0, 0.66), 1.388958, 1e-6);
  EXPECT_NEAR(wavelength(2.0, 0.66), 4.52367, 1e-5);
  // (a)'s Stokes check: T = 1.5 s, d = 0.6 m -> k = 2.101122, L = 2.990395.
  EXPECT_NEAR(wavenumberFromPeriod(1.5, 0.6), 2.101122, 1e-6);
  EXPECT_NEAR(wavelength(1.5, 0.6), 2.990395, 1e-6);
}

// The relation holds to rounding over kd from 1e-3 to 1e3.
TEST(Dispersion, ResidualAtMachinePrecision) {
  for (double d : {0.01, 0.1, 0.5, 2.0, 50.0})
    for (double T : {0.3, 0.8, 1.2, 3.0, 10.0, 60.0}) {
      const double w = 2 * pi / T, k = wavenumber(w, d, g);
      EXPECT_NEAR(g * k * std::tanh(k * d) / (w * w), 1.0, 1e-14) << "d " << d << " T " << T;
      EXPECT_NEAR(angularFrequency(k, d, g) / w, 1.0, 1e-14);
    }
}

TEST(Dispersion, DeepAndShallowLimits) {
  // Deep: kd = 100 -> tanh = 1 to 1e-86.
  const double wDeep = 2 * pi / 1.0;
  EXPECT_NEAR(wavenumber(wDeep, 100.0) / (wDeep * wDeep / g), 1.0, 1e-14);
  // Shallow: k = omega/sqrt(gd) (1 + (kd)^2/6 + ...): within 1e-5 at kd ~ 0.005.
  const double d = 0.05, wShallow = 2 * pi / 60.0, kShallow = wShallow / std::sqrt(g * d);
  ASSERT_LT(kShallow * d, 0.01);
  EXPECT_NEAR(wavenumber(wShallow, d) / kShallow, 1.0, 1e-5);
  EXPECT_GT(wavenumber(wShallow, d), kShallow);  // the first correction is positive
  EXPECT_EQ(wavenumber(0.0, 1.0), 0.0);
}

TEST(Dispersion, BadInputIsAnError) {
  EXPECT_THROW(wavenumber(1.0, 0.0), sph::FatalError);
  EXPECT_THROW(wavenumber(-1.0, 1.0), sph::FatalError);
  EXPECT_THROW(wavenumberFromPeriod(0.0, 1.0), sph::FatalError);
}
