#include "waves/StokesWave.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/Error.hpp"
#include "waves/Dispersion.hpp"

namespace sph::waves {

namespace {
constexpr double pi = std::numbers::pi;
}

StokesWave::StokesWave(const StokesParameters& p) : p_(p) {
  if (!(p.height >= 0) || !(p.period > 0) || !(p.depth > 0) || !(p.g > 0) || !(p.rho > 0))
    throw FatalError("StokesWave: needs H >= 0, T > 0, d > 0, g > 0, rho > 0 (got H " +
                     std::to_string(p.height) + ", T " + std::to_string(p.period) + ", d " +
                     std::to_string(p.depth) + ")");
  if (p.order != 1 && p.order != 2)
    throw FatalError("StokesWave: order must be 1 or 2 (got " + std::to_string(p.order) + ")");
  omega_ = 2 * pi / p.period;
  k_ = wavenumber(omega_, p.depth, p.g);
  if (p.order == 2) {
    // (pi H^2 / 8L) cosh kd (2 + cosh 2kd) / sinh^3 kd
    const double kd = k_ * p.depth, s = std::sinh(kd);
    eta2_ =
        pi * p.height * p.height / (8 * wavelength()) * std::cosh(kd) * (2 + std::cosh(2 * kd)) / (s * s * s);
  }
}

double StokesWave::wavelength() const { return 2 * pi / k_; }

double StokesWave::steepnessLimit() const {
  const double kd = k_ * p_.depth, s = std::sinh(kd);
  return s * s * s / (pi * std::cosh(kd) * (2 + std::cosh(2 * kd)));
}

double StokesWave::eta(double x, double t) const {
  const double th = theta(x, t);
  return 0.5 * p_.height * std::cos(th) + eta2_ * std::cos(2 * th);
}

// u = (H/2) omega cosh k(z+d)/sinh kd cos th + (3/4)(pi H/L)^2 c cosh 2k(z+d)/sinh^4 kd cos 2th
double StokesWave::u(double x, double z, double t) const {
  const double th = theta(x, t), kd = k_ * p_.depth, kz = k_ * (z + p_.depth);
  double v = 0.5 * p_.height * omega_ * std::cosh(kz) / std::sinh(kd) * std::cos(th);
  if (p_.order == 2) {
    const double s2 = std::sinh(kd) * std::sinh(kd), r = pi * p_.height / wavelength();
    v += 0.75 * r * r * celerity() * std::cosh(2 * kz) / (s2 * s2) * std::cos(2 * th);
  }
  return v;
}

double StokesWave::w(double x, double z, double t) const {
  const double th = theta(x, t), kd = k_ * p_.depth, kz = k_ * (z + p_.depth);
  double v = 0.5 * p_.height * omega_ * std::sinh(kz) / std::sinh(kd) * std::sin(th);
  if (p_.order == 2) {
    const double s2 = std::sinh(kd) * std::sinh(kd), r = pi * p_.height / wavelength();
    v += 0.75 * r * r * celerity() * std::sinh(2 * kz) / (s2 * s2) * std::sin(2 * th);
  }
  return v;
}

// p = -rho g z + rho g (H/2) cosh k(z+d)/cosh kd cos th
//   + (3/4) rho g (pi H^2/L)/sinh 2kd [cosh 2k(z+d)/sinh^2 kd - 1/3] cos 2th
//   - (1/4) rho g (pi H^2/L)/sinh 2kd [cosh 2k(z+d) - 1]
double StokesWave::pressure(double x, double z, double t, PressureKind kind) const {
  const double th = theta(x, t), kd = k_ * p_.depth, kz = k_ * (z + p_.depth), rg = p_.rho * p_.g;
  double p = rg * 0.5 * p_.height * std::cosh(kz) / std::cosh(kd) * std::cos(th);
  if (p_.order == 2) {
    const double q = rg * pi * p_.height * p_.height / wavelength() / std::sinh(2 * kd);
    const double s = std::sinh(kd);
    p += 0.75 * q * (std::cosh(2 * kz) / (s * s) - 1.0 / 3.0) * std::cos(2 * th);
    p -= 0.25 * q * (std::cosh(2 * kz) - 1);
  }
  if (kind == PressureKind::total) p -= rg * z;
  return p;
}

}  // namespace sph::waves
