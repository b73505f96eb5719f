#include "waves/Dispersion.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/Error.hpp"

namespace sph::waves {

namespace {
constexpr int maxNewtonSteps = 50;  // 2-4 from the Fenton-McKee start (formulas.md (a))
}

double wavenumber(double omega, double depth, double g) {
  if (!(depth > 0) || !(g > 0) || !(omega >= 0) || !std::isfinite(omega))
    throw FatalError("wavenumber: needs depth > 0, g > 0 and a finite omega >= 0 (got depth " +
                     std::to_string(depth) + ", g " + std::to_string(g) + ", omega " + std::to_string(omega) +
                     ")");
  if (omega == 0) return 0;
  // Start: k0 = omega^2/g, k = k0 / tanh((k0 d)^(3/4))^(2/3) (Fenton & McKee 1990, ~1.7 %).
  const double k0 = omega * omega / g;
  double k = k0 / std::pow(std::tanh(std::pow(k0 * depth, 0.75)), 2.0 / 3.0);
  // Newton on f(k) = g k tanh(kd) - omega^2, f' = g tanh(kd) + g k d sech^2(kd).
  for (int i = 0; i < maxNewtonSteps; ++i) {
    const double t = std::tanh(k * depth), sech = 1 / std::cosh(k * depth);
    const double f = g * k * t - omega * omega, df = g * t + g * k * depth * sech * sech;
    const double next = k - f / df;
    const bool done = std::abs(next - k) <= 4 * std::numeric_limits<double>::epsilon() * next;
    k = next;
    if (done) break;
  }
  return k;
}

double wavenumberFromPeriod(double period, double depth, double g) {
  if (!(period > 0))
    throw FatalError("wavenumber: the period must be > 0 (got " + std::to_string(period) + ")");
  return wavenumber(2 * std::numbers::pi / period, depth, g);
}

double wavelength(double period, double depth, double g) {
  return 2 * std::numbers::pi / wavenumberFromPeriod(period, depth, g);
}

double angularFrequency(double k, double depth, double g) { return std::sqrt(g * k * std::tanh(k * depth)); }

}  // namespace sph::waves
