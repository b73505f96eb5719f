#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Error.hpp"
#include "waves/piston/WindowMean.hpp"

using sph::waves::WindowMean;

namespace {
// An offset plus a wave at the window's frequency and its second harmonic, sampled with an
// uneven step (as the solver's variable dt).
double signal(double t) {
  const double w = 2 * std::numbers::pi / 1.2;
  return 0.004 + 0.06 * std::cos(w * t + 0.3) + 0.01 * std::sin(2 * w * t);
}
double stepAt(int k) { return 3e-4 * (1 + 0.4 * std::sin(0.01 * k)); }
}  // namespace

// After one period the mean is the offset: the wave and its harmonic are taken out exactly
// (to the trapezoids' and the interpolation's error).
TEST(WindowMean, KeepsTheOffsetAndDropsTheWave) {
  WindowMean m(1.2);
  double t = 0, mean = 0;
  for (int k = 0; t < 5; ++k, t += stepAt(k)) {
    mean = m.add(t, signal(t));
    if (t > 1.25) {
      ASSERT_NEAR(mean, 0.004, 2e-6) << "t " << t;
    }
  }
}

// A step in the offset is learned within one window (a first-order filter of time constant
// 3 T would still be a quarter short after 4 periods).
TEST(WindowMean, LearnsAStepWithinOneWindow) {
  WindowMean m(1.2);
  double t = 0, mean = 0;
  for (int k = 0; t < 6; ++k, t += stepAt(k)) {
    mean = m.add(t, signal(t) + (t > 3 ? 0.01 : 0.0));
    if (t > 3.0 + 1.21) {
      ASSERT_NEAR(mean, 0.014, 2e-6) << "t " << t;
    }
    if (t > 3.5 && t < 3.6) {
      ASSERT_GT(std::abs(mean - 0.004), 0.002);  // partway through the window
    }
  }
}

// Before a whole window: the mean since the first sample (the first sample itself at first).
TEST(WindowMean, ShortHistoryIsTheMeanSoFar) {
  WindowMean m(1.0);
  EXPECT_EQ(m.add(2.0, 5.0), 5.0);
  EXPECT_NEAR(m.add(2.5, 7.0), 6.0, 1e-15);  // trapezoid over [2, 2.5]
}

// A restart from the written state continues exactly as the run that did not stop.
TEST(WindowMean, RestartContinuesAlike) {
  WindowMean a(1.2), b(1.2);
  double t = 0;
  int k = 0;
  for (; t < 2.0; ++k, t += stepAt(k)) a.add(t, signal(t));
  b.setState(a.state());
  for (; t < 4.0; ++k, t += stepAt(k)) ASSERT_EQ(a.add(t, signal(t)), b.add(t, signal(t)));
  EXPECT_THROW(b.setState({1.0, 2.0}), sph::FatalError);
  EXPECT_THROW(WindowMean(0.0), sph::FatalError);
}
