// Tait equation of state, paper Eq. 10, and the hydrostatic density of formulas.md (e).
#include <gtest/gtest.h>

#include <cmath>

#include "sph/SchemeSettings.hpp"
#include "sph/TaitEOS.hpp"

using namespace sph;

TEST(EosTait, StiffnessB) {
  const TaitEOS eos(1000, 20, 7);
  EXPECT_DOUBLE_EQ(eos.B, 20.0 * 20.0 * 1000.0 / 7.0);  // B = c0^2 rho0 / gamma
  SchemeSettings s;
  s.rho0 = 1025;
  s.c0 = 31;
  s.gamma = 7;
  EXPECT_DOUBLE_EQ(s.B(), 31.0 * 31.0 * 1025.0 / 7.0);
  EXPECT_DOUBLE_EQ(TaitEOS(s.rho0, s.c0, s.gamma).B, s.B());
  EXPECT_EQ(eos.pressure(1000), 0.0);
  // c^2 = dp/drho = c0^2 at rho0.
  EXPECT_NEAR(eos.soundSpeed2(1000, 0), 400.0, 1e-12);
}

// p(rho) = B [(rho/rho0)^gamma - 1] against std::pow, and dp/drho = soundSpeed2 by differences.
TEST(EosTait, PressureFormulaAndSoundSpeed) {
  for (double gamma : {7.0, 1.4}) {
    const TaitEOS eos(998.2, 15, gamma);
    const double B = 15.0 * 15.0 * 998.2 / gamma;
    for (int i = 0; i <= 100; ++i) {
      const double rho = 998.2 * (0.9 + 0.2 * i / 100.0);
      const double p = eos.pressure(rho);
      EXPECT_NEAR(p, B * (std::pow(rho / 998.2, gamma) - 1), 1e-13 * B) << gamma << ' ' << rho;
      const double e = 1e-4;
      const double dpdrho = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2 * e);
      EXPECT_NEAR(eos.soundSpeed2(rho, p), dpdrho, 1e-7 * dpdrho);
    }
  }
}

TEST(EosTait, DensityInvertsPressure) {
  for (double gamma : {7.0, 1.4}) {
    const TaitEOS eos(1000, 20, gamma);
    for (int i = 0; i <= 200; ++i) {
      const double p = eos.B * (-0.5 + 5.5 * i / 200.0);
      EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-12 * eos.B) << gamma << ' ' << p;
      const double rho = 1000 * (0.95 + 0.1 * i / 200.0);
      EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-12 * rho);
    }
  }
}

// formulas.md (e): rho(z) = rho0 [1 + rho0 g (d - z)/B]^(1/gamma); linearised rho0 + p/c0^2;
// d = 0.55 m gives p_bed = 5395.5 Pa.
TEST(EosTait, HydrostaticDensity) {
  const double rho0 = 1000, c0 = 20, g = 9.81;
  const TaitEOS eos(rho0, c0, 7);
  const double B = c0 * c0 * rho0 / 7;
  for (double depth : {0.0, 0.01, 0.1, 0.55, 1.0}) {
    const double rho = eos.hydrostaticDensity(g, depth);
    EXPECT_NEAR(rho, rho0 * std::pow(1 + rho0 * g * depth / B, 1.0 / 7), 1e-12 * rho0);
    EXPECT_NEAR(eos.pressure(rho), rho0 * g * depth, 1e-9 * B);
    // Series in x = p/(rho0 c0^2): rho = rho0 + p/c0^2 - (gamma - 1)/2 rho0 x^2 + 13 rho0 x^3 - ...
    const double p = rho0 * g * depth, x = p / (rho0 * c0 * c0);
    EXPECT_NEAR(rho, rho0 + p / (c0 * c0) - 3 * rho0 * x * x, 20 * rho0 * x * x * x + 1e-12);
  }
  EXPECT_NEAR(eos.pressure(eos.hydrostaticDensity(g, 0.55)), 5395.5, 1e-6);
}
