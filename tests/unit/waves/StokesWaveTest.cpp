// Stokes first- and second-order waves in finite depth (formulas.md (a)): the check values,
// and properties that hold only if every term is right: mean level zero, mass conservation
// and irrotationality (finite differences), the dynamic surface condition p(eta) = 0 to
// third order, deep-water limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Error.hpp"
#include "waves/StokesWave.hpp"

using namespace sph::waves;

namespace {

constexpr double pi = std::numbers::pi;

StokesWave wave(double H, double T, double d, int order = 2, double phase = 0) {
  StokesParameters p;
  p.height = H, p.period = T, p.depth = d, p.order = order, p.phase = phase;
  return StokesWave(p);
}

}  // namespace

// formulas.md (a): H = 0.10, T = 1.5, d = 0.60, x = 0, t = 0, z = -0.10 (rho 1000, g 9.81).
TEST(StokesWave, CheckValues) {
  const StokesWave s = wave(0.10, 1.5, 0.60);
  EXPECT_NEAR(s.k(), 2.101122, 1e-6);
  EXPECT_NEAR(s.wavelength(), 2.990395, 1e-6);
  EXPECT_NEAR(s.eta(0, 0), 0.054844, 1e-6);
  EXPECT_NEAR(s.u(0, -0.10, 0), 0.217046, 1e-6);
  EXPECT_NEAR(s.w(0, -0.10, 0), 0.0, 1e-15);
  EXPECT_NEAR(s.pressure(0, -0.10, 0), 1396.41, 0.01);
  EXPECT_NEAR(s.pressure(0, -0.10, 0, PressureKind::dynamic), 1396.41 - 1000 * 9.81 * 0.10, 0.01);
  // Limit H/L 0.0863 (no secondary crest) vs the wave's 0.0334.
  EXPECT_NEAR(s.steepnessLimit(), 0.0863, 1e-4);
  EXPECT_NEAR(0.10 / s.wavelength(), 0.0334, 1e-4);
}

// The equivalent form of the second-harmonic amplitude: (k H^2/16)(3 coth^3 kd - coth kd).
TEST(StokesWave, SecondHarmonicEquivalentForm) {
  for (double d : {0.2, 0.6, 3.0}) {
    const StokesWave s = wave(0.05, 1.3, d);
    const double c = 1 / std::tanh(s.k() * d);
    EXPECT_NEAR(s.secondHarmonicAmplitude(), s.k() * 0.05 * 0.05 / 16 * (3 * c * c * c - c), 1e-15);
  }
  EXPECT_EQ(wave(0.05, 1.3, 0.6, 1).secondHarmonicAmplitude(), 0.0);
}

// Deep water: eta2 -> k a^2 / 2; u, w decay as e^{kz} at first order, e^{2kz}·sinh^-4 -> 0.
TEST(StokesWave, DeepWaterLimit) {
  const double H = 0.1, T = 1.0;
  const StokesWave s = wave(H, T, 50.0);
  const double a = H / 2, k = s.k();
  EXPECT_NEAR(k, std::pow(2 * pi / T, 2) / 9.81, 1e-12);
  EXPECT_NEAR(s.secondHarmonicAmplitude() / (0.5 * k * a * a), 1.0, 1e-12);
  EXPECT_NEAR(s.u(0.3, -0.4, 0.1), a * s.omega() * std::exp(-0.4 * k) * std::cos(k * 0.3 - s.omega() * 0.1),
              1e-10);
}

// The mean of eta over a period is zero at both orders (Simpson's rule, 2000 intervals).
TEST(StokesWave, MeanLevelZeroOverAPeriod) {
  for (int order : {1, 2}) {
    const StokesWave s = wave(0.12, 1.2, 0.5, order, 0.7);
    const int n = 2000;
    const double T = 1.2, x = 1.37;
    double sum = 0, sumSq = 0;
    for (int i = 0; i <= n; ++i) {
      const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2), e = s.eta(x, T * i / n);
      sum += wgt * e;
      sumSq += wgt * e * e;
    }
    EXPECT_NEAR(sum / (3.0 * n), 0.0, 1e-12) << "order " << order;
    EXPECT_GT(sumSq / (3.0 * n), 0.12 * 0.12 / 8 * 0.99);  // not trivially zero
  }
}

// du/dx + dw/dz = 0 and du/dz - dw/dx = 0 in the fluid (central differences, step 1e-5 m).
TEST(StokesWave, IncompressibleAndIrrotational) {
  const StokesWave s = wave(0.12, 1.2, 0.5);
  const double e = 1e-5, t = 0.37;
  for (double x : {0.0, 0.4, 1.1})
    for (double z : {-0.49, -0.3, -0.05}) {
      const double dudx = (s.u(x + e, z, t) - s.u(x - e, z, t)) / (2 * e);
      const double dwdz = (s.w(x, z + e, t) - s.w(x, z - e, t)) / (2 * e);
      const double dudz = (s.u(x, z + e, t) - s.u(x, z - e, t)) / (2 * e);
      const double dwdx = (s.w(x + e, z, t) - s.w(x - e, z, t)) / (2 * e);
      const double scale = s.omega() * std::abs(dudx) + 1e-3;
      EXPECT_NEAR(dudx + dwdz, 0.0, 1e-6 * scale) << x << ' ' << z;
      EXPECT_NEAR(dudz - dwdx, 0.0, 1e-6 * scale) << x << ' ' << z;
    }
  // At the bed w = 0.
  EXPECT_NEAR(s.w(0.3, -0.5, 0.2), 0.0, 1e-15);
}

// Dynamic surface condition: p(x, eta, t) = 0. Expanding p about z = 0, the first order
// cancels exactly, the second order only when the second-order terms of eta and p are
// consistent; the residual then falls as H^3 (ratio 8 when H halves), at first order as H^2
// (ratio 4). Max over one wavelength.
TEST(StokesWave, PressureVanishesAtTheSurfaceToThirdOrder) {
  const auto residual = [](double H, int order) {
    const StokesWave s = wave(H, 1.5, 0.6, order);
    double worst = 0;
    for (int i = 0; i < 64; ++i) {
      const double x = s.wavelength() * i / 64;
      worst = std::max(worst, std::abs(s.pressure(x, s.eta(x, 0), 0)));
    }
    return worst;  // [Pa]
  };
  const double r2 = residual(0.04, 2) / residual(0.02, 2), r1 = residual(0.04, 1) / residual(0.02, 1);
  EXPECT_GT(r2, 7.0) << "second order: residual ratio " << r2;
  EXPECT_LT(r2, 9.0);
  EXPECT_NEAR(r1, 4.0, 0.5);
  EXPECT_LT(residual(0.04, 2), 0.2 * residual(0.04, 1));
}

// The steady term vanishes at the bed: over a period the mean bed pressure is hydrostatic.
TEST(StokesWave, MeanBedPressureIsHydrostatic) {
  const StokesWave s = wave(0.12, 1.2, 0.5);
  const int n = 400;
  double mean = 0;
  for (int i = 0; i < n; ++i) mean += s.pressure(0.2, -0.5, 1.2 * i / n, PressureKind::dynamic) / n;
  EXPECT_NEAR(mean, 0.0, 1e-9);
  EXPECT_LT(s.pressure(0.2, -0.2, 0.3, PressureKind::dynamic) -
                s.pressure(0.2, -0.2, 0.3, PressureKind::total) + 1000 * 9.81 * 0.2,
            1e-9);
}

// Phase: theta = k x - omega t + phase; a crest travels at c.
TEST(StokesWave, PhaseAndCelerity) {
  const StokesWave s = wave(0.1, 1.5, 0.6, 2, 0.4);
  EXPECT_NEAR(s.eta(0.0, 0.0), s.eta(s.celerity() * 0.31, 0.31), 1e-12);
  EXPECT_NEAR(s.eta(-0.4 / s.k(), 0.0), 0.05 + s.secondHarmonicAmplitude(), 1e-12);
}

TEST(StokesWave, BadParametersAreErrors) {
  EXPECT_THROW(wave(0.1, 1.5, 0.6, 3), sph::FatalError);
  EXPECT_THROW(wave(0.1, 0.0, 0.6), sph::FatalError);
  EXPECT_THROW(wave(0.1, 1.5, -1.0), sph::FatalError);
}
