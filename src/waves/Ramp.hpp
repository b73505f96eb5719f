#pragma once
// Ramp factor r(t) that brings a wave maker in smoothly from rest:
//   halfCosine: r = (1 - cos(pi t / Tr)) / 2 for 0 <= t < Tr, 1 after (r, r' continuous; r'(0) = 0)
//   tanh:       r = tanh(3 t / Tr) for t >= 0 (r(Tr) = 0.995; r jumps in slope, r'(0) = 3/Tr)
//   none:       r = 1
// r = 0 for t < 0 in every case but none. A ramp time Tr = 0 is no ramp.
// A stop time Ts (a wave train) mirrors the ramp at its end: r(t) = r_up(t) r_up(Ts - t), so the
// maker winds down over [Ts - Tr, Ts] and stands still after (none: r drops to 0 at Ts).
#include <limits>
#include <string>
#include <vector>

namespace sph::waves {

class Ramp {
 public:
  enum class Type { none, halfCosine, tanh };
  Ramp() = default;
  // FatalError when rampTime < 0 or stopTime < 2 rampTime; stopTime infinite: no stop.
  Ramp(Type type, double rampTime, double stopTime = std::numeric_limits<double>::infinity());

  // "none" | "halfCosine" | "tanh" (FatalError naming the valid words otherwise).
  static Type typeFromName(const std::string& name);
  static std::vector<std::string> names() { return {"none", "halfCosine", "tanh"}; }

  Type type() const { return type_; }
  double time() const { return time_; }
  double stopTime() const { return stop_; }
  double value(double t) const;                        // r(t) in [0, 1]
  double rate(double t) const;                         // dr/dt
  double startValue(double t) const { return up(t); }  // the ramp-up alone (no stop)

 private:
  double up(double t) const;  // the ramp-up alone
  double upRate(double t) const;
  Type type_ = Type::none;
  double time_ = 0;
  double stop_ = std::numeric_limits<double>::infinity();
};

}  // namespace sph::waves
