// Piston wave maker (formulas.md (b)): Biesel's H/S0, Madsen's second-order paddle motion,
// the ramp, and the velocity as the derivative of the displacement.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Error.hpp"
#include "waves/PistonTransfer.hpp"

using namespace sph::waves;

namespace {

StokesParameters target(double H, double T, double d, int order, double phase = 0) {
  StokesParameters p;
  p.height = H, p.period = T, p.depth = d, p.order = order, p.phase = phase;
  return p;
}

}  // namespace

// formulas.md (b): H = 0.15, T = 2, d = 0.66: kd = 0.916712, H/S0 = 0.904532, S0 = 0.165832,
// second-harmonic paddle amplitude 1.6419e-3 m, H L^2/d^3 = 10.68 < 26.32.
TEST(PistonTransfer, CheckValues) {
  const PistonWaveMaker p(target(0.15, 2.0, 0.66, 2));
  EXPECT_NEAR(p.target().k() * 0.66, 0.916712, 1e-6);
  EXPECT_NEAR(p.heightToStroke(), 0.904532, 1e-6);
  EXPECT_NEAR(p.stroke(), 0.165832, 1e-6);
  // The quoted 1.6419e-3 is the formula to 0.2 % (it gives 1.6444e-3; the check's rounding).
  EXPECT_NEAR(p.secondOrderAmplitude(), 1.6419e-3, 4e-6);
  EXPECT_NEAR(p.madsenParameter(), 10.68, 0.01);
  EXPECT_NEAR(PistonWaveMaker::madsenLimit(), 26.32, 0.01);
  EXPECT_TRUE(p.madsenValid());
  EXPECT_EQ(PistonWaveMaker(target(0.15, 2.0, 0.66, 1)).secondOrderAmplitude(), 0.0);
  // A long wave in shallow water breaks Madsen's condition.
  EXPECT_FALSE(PistonWaveMaker(target(0.05, 8.0, 0.3, 2)).madsenValid());
}

// The two forms of m1 agree; shallow m1 -> kd, deep m1 -> 2.
TEST(PistonTransfer, TransferLimits) {
  for (double kd : {0.1, 0.9, 3.0}) {
    const double alt = 2 * std::sinh(kd) * std::sinh(kd) / (std::sinh(kd) * std::cosh(kd) + kd);
    EXPECT_NEAR(pistonHeightToStroke(kd, 1.0), alt, 1e-14);
  }
  EXPECT_NEAR(pistonHeightToStroke(1e-3, 1.0) / 1e-3, 1.0, 1e-6);
  EXPECT_NEAR(pistonHeightToStroke(30.0, 1.0), 2.0, 1e-12);
}

// First order, after the ramp: X = (S0/2) sin(omega t - phase), its velocity in phase with the
// target wave's u at the paddle (x = 0).
TEST(PistonTransfer, FirstOrderMotionInPhaseWithTheWave) {
  const double phase = 0.6;
  const PistonWaveMaker p(target(0.1, 1.5, 0.6, 1, phase), Ramp(Ramp::Type::halfCosine, 3.0));
  const double w = p.target().omega(), a = 0.5 * p.stroke();
  for (double t : {3.0, 3.4, 5.77}) {
    EXPECT_NEAR(p.displacement(t), a * std::sin(w * t - phase), 1e-14);
    EXPECT_NEAR(p.velocity(t) / (a * w),
                p.target().u(0, -0.3, t) /
                    (0.05 * w * std::cosh(p.target().k() * 0.3) / std::sinh(p.target().k() * 0.6)),
                1e-12);
  }
}

// Velocity = d(displacement)/dt (central differences) through and after the ramp, both ramps.
TEST(PistonTransfer, VelocityIsTheDerivativeOfTheDisplacement) {
  for (const auto type : {Ramp::Type::halfCosine, Ramp::Type::tanh, Ramp::Type::none}) {
    const PistonWaveMaker p(target(0.12, 1.2, 0.5, 2, 0.3), Ramp(type, 2.4));
    const double e = 1e-6;
    for (double t : {0.1, 0.8, 2.0, 2.3, 2.9, 7.1}) {
      const double fd = (p.displacement(t + e) - p.displacement(t - e)) / (2 * e);
      EXPECT_NEAR(p.velocity(t), fd, 1e-7) << "ramp " << int(type) << " t " << t;
    }
  }
}

TEST(PistonTransfer, RampStartsAtRestAndEnds) {
  const Ramp r(Ramp::Type::halfCosine, 2.0);
  EXPECT_EQ(r.value(0), 0.0);
  EXPECT_EQ(r.value(-1), 0.0);
  EXPECT_EQ(r.rate(0), 0.0);
  EXPECT_NEAR(r.value(1.0), 0.5, 1e-15);
  EXPECT_EQ(r.value(2.0), 1.0);
  EXPECT_NEAR(Ramp(Ramp::Type::tanh, 2.0).value(2.0), std::tanh(3.0), 1e-15);
  EXPECT_EQ(Ramp(Ramp::Type::halfCosine, 0.0).value(0.0), 1.0);  // no ramp time: no ramp
  const PistonWaveMaker p(target(0.1, 1.5, 0.6, 2), Ramp(Ramp::Type::halfCosine, 3.0));
  EXPECT_EQ(p.displacement(0), 0.0);
  EXPECT_EQ(p.velocity(0), 0.0);
  EXPECT_THROW(Ramp::typeFromName("linear"), sph::FatalError);
  EXPECT_EQ(Ramp::typeFromName("tanh"), Ramp::Type::tanh);
}

// A wave train: the ramp mirrored at the stop time; the paddle at rest at its start position after.
TEST(PistonTransfer, WaveTrainStopsAtRest) {
  const Ramp r(Ramp::Type::halfCosine, 1.2, 6.0);
  EXPECT_EQ(r.value(3.0), 1.0);
  EXPECT_NEAR(r.value(6.0 - 0.6), 0.5, 1e-15);
  EXPECT_NEAR(r.value(6.0 - 0.3), r.value(0.3), 1e-15);
  EXPECT_EQ(r.value(6.0), 0.0);
  EXPECT_EQ(r.value(9.0), 0.0);
  EXPECT_EQ(r.rate(9.0), 0.0);
  EXPECT_THROW(Ramp(Ramp::Type::halfCosine, 1.2, 2.0), sph::FatalError);  // shorter than both ramps
  for (const auto type : {Ramp::Type::halfCosine, Ramp::Type::tanh}) {
    const PistonWaveMaker p(target(0.04, 1.2, 0.5, 1, 0.3), Ramp(type, 1.2, 6.0));
    const double e = 1e-6;
    for (double t : {0.5, 3.0, 5.1, 5.7, 5.99}) {
      const double fd = (p.displacement(t + e) - p.displacement(t - e)) / (2 * e);
      EXPECT_NEAR(p.velocity(t), fd, 1e-7) << "ramp " << int(type) << " t " << t;
    }
    EXPECT_NEAR(p.displacement(6.0), 0.0, 1e-15);
    EXPECT_EQ(p.velocity(7.0), 0.0);
  }
}

// Over a period after the ramp the paddle's mean position is zero (no drift from the 2-omega term).
TEST(PistonTransfer, NoMeanDrift) {
  const PistonWaveMaker p(target(0.12, 1.2, 0.5, 2, 0.2), Ramp(Ramp::Type::halfCosine, 2.4));
  const int n = 1000;
  double mean = 0;
  for (int i = 0; i < n; ++i) mean += p.displacement(5.0 + 1.2 * i / n) / n;
  EXPECT_NEAR(mean, 0.0, 1e-15);
}
