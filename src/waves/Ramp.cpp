#include "waves/Ramp.hpp"

#include <cmath>
#include <numbers>

#include "core/Error.hpp"

namespace sph::waves {

namespace {
constexpr double tanhRate = 3;  // tanh(3) = 0.995 at the ramp time
}

Ramp::Ramp(Type type, double rampTime, double stopTime) : type_(type), time_(rampTime), stop_(stopTime) {
  if (!(rampTime >= 0))
    throw FatalError("Ramp: the ramp time must be >= 0 (got " + std::to_string(rampTime) + ")");
  if (!(stopTime >= 2 * rampTime))
    throw FatalError("Ramp: the stop time must be >= twice the ramp time " + std::to_string(2 * rampTime) +
                     " (got " + std::to_string(stopTime) + ")");
  if (rampTime == 0) type_ = Type::none;
}

Ramp::Type Ramp::typeFromName(const std::string& name) {
  if (name == "none") return Type::none;
  if (name == "halfCosine") return Type::halfCosine;
  if (name == "tanh") return Type::tanh;
  throw FatalError("Unknown ramp '" + name + "'; valid: " + joinNames(names()));
}

double Ramp::value(double t) const {
  if (stop_ == std::numeric_limits<double>::infinity()) return up(t);
  if (type_ == Type::none) return t < stop_ ? 1 : 0;
  return up(t) * up(stop_ - t);
}

double Ramp::rate(double t) const {
  if (stop_ == std::numeric_limits<double>::infinity()) return upRate(t);
  if (type_ == Type::none) return 0;
  return upRate(t) * up(stop_ - t) - up(t) * upRate(stop_ - t);
}

double Ramp::up(double t) const {
  if (type_ == Type::none) return 1;
  if (t <= 0) return 0;
  if (type_ == Type::tanh) return std::tanh(tanhRate * t / time_);
  return t >= time_ ? 1 : 0.5 * (1 - std::cos(std::numbers::pi * t / time_));
}

double Ramp::upRate(double t) const {
  if (type_ == Type::none || t < 0) return 0;
  if (type_ == Type::tanh) {
    const double c = std::cosh(tanhRate * t / time_);
    return tanhRate / time_ / (c * c);
  }
  return t >= time_ ? 0 : 0.5 * std::numbers::pi / time_ * std::sin(std::numbers::pi * t / time_);
}

}  // namespace sph::waves
