#pragma once
// Running mean of a sampled signal over its last `window` seconds. Over one wave period T the
// mean of e(t) on [t - T, t] is e's steady and slow part; e minus it keeps the part at the wave
// frequency 2 pi / T and its harmonics exactly (a moving average's zeros), where a first-order
// filter would either lag a steady offset by many periods or bite into the wave. The integral
// I(t) of e (trapezoids) is kept at about `samples` points per window, interpolated linearly;
// until a whole window has passed, the mean since the first sample.
#include <deque>
#include <utility>
#include <vector>

namespace sph::waves {

class WindowMean {
 public:
  explicit WindowMean(double window = 1, int samples = 200);

  // Adds the sample v at time t (t increasing) and returns the mean over [t - window, t].
  double add(double t, double v);

  // The state for a restart (flat numbers) and setting it back: add() then continues alike.
  std::vector<double> state() const;
  void setState(const std::vector<double>& s);  // FatalError on a malformed list

 private:
  double window_, spacing_;
  bool started_ = false;
  double lastT_ = 0, lastV_ = 0, lastI_ = 0;
  std::deque<std::pair<double, double>> kept_;  // (t, I) at least spacing_ apart
};

}  // namespace sph::waves
