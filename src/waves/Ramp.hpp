#pragma once
// Ramp factor r(t) that brings a wave maker in smoothly from rest:
//   halfCosine: r = (1 - cos(pi t / Tr)) / 2 for 0 <= t < Tr, 1 after (r, r' continuous; r'(0) = 0)
//   tanh:       r = tanh(3 t / Tr) for t >= 0 (r(Tr) = 0.995; r jumps in slope, r'(0) = 3/Tr)
//   none:       r = 1
// r = 0 for t < 0 in every case but none. A ramp time Tr = 0 is no ramp.
#include <string>
#include <vector>

namespace sph::waves {

class Ramp {
 public:
  enum class Type { none, halfCosine, tanh };
  Ramp() = default;
  Ramp(Type type, double rampTime);  // FatalError when rampTime < 0

  // "none" | "halfCosine" | "tanh" (FatalError naming the valid words otherwise).
  static Type typeFromName(const std::string& name);
  static std::vector<std::string> names() { return {"none", "halfCosine", "tanh"}; }

  Type type() const { return type_; }
  double time() const { return time_; }
  double value(double t) const;  // r(t) in [0, 1]
  double rate(double t) const;   // dr/dt

 private:
  Type type_ = Type::none;
  double time_ = 0;
};

}  // namespace sph::waves
