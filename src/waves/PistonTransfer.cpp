#include "waves/PistonTransfer.hpp"

#include <cmath>
#include <numbers>

namespace sph::waves {

double pistonHeightToStroke(double k, double depth) {
  const double kd = k * depth, s = std::sinh(kd);
  return 4 * s * s / (2 * kd + std::sinh(2 * kd));
}

PistonWaveMaker::PistonWaveMaker(const StokesParameters& target, const Ramp& ramp)
    : wave_(target), ramp_(ramp) {
  const double d = target.depth, kd = wave_.k() * d, H = target.height;
  m1_ = pistonHeightToStroke(wave_.k(), d);
  if (target.order == 2) {
    const double s = std::sinh(kd);
    x2_ = H * H / (32 * d) * (3 * std::cosh(kd) / (s * s * s) - 2 / m1_);
  }
}

double PistonWaveMaker::madsenParameter() const {
  const double L = wave_.wavelength(), d = wave_.parameters().depth;
  return wave_.parameters().height * L * L / (d * d * d);
}

double PistonWaveMaker::madsenLimit() { return 8 * std::numbers::pi * std::numbers::pi / 3; }

double PistonWaveMaker::displacement(double t) const {
  const double arg = wave_.omega() * t - wave_.parameters().phase, r = ramp_.value(t);
  return r * 0.5 * stroke() * std::sin(arg) + r * r * x2_ * std::sin(2 * arg);
}

double PistonWaveMaker::velocity(double t) const {
  const double w = wave_.omega(), arg = w * t - wave_.parameters().phase;
  const double r = ramp_.value(t), dr = ramp_.rate(t), a1 = 0.5 * stroke();
  return dr * a1 * std::sin(arg) + r * a1 * w * std::cos(arg) + 2 * r * dr * x2_ * std::sin(2 * arg) +
         r * r * x2_ * 2 * w * std::cos(2 * arg);
}

}  // namespace sph::waves
