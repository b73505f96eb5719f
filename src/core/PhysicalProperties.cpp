#include "core/PhysicalProperties.hpp"

#include <cmath>

namespace sph {

PhysicalProperties PhysicalProperties::read(const Dictionary& d) {
  PhysicalProperties p;
  p.rho0 = d.getScalarOr("rho0", p.rho0);
  p.nu = d.getScalarOr("nu", p.nu);
  p.g = d.getVectorOr("g", p.g);
  if (!(p.rho0 > 0)) d.error("rho0", "expected a positive density");
  if (p.nu < 0) d.error("nu", "expected a viscosity >= 0");
  return p;
}

SoundSpeed SoundSpeed::read(const Dictionary& d, const PhysicalProperties& phys, double Hmax) {
  SoundSpeed s;
  s.gamma = d.getScalarOr("gamma", 7.0);
  if (d.found("c0")) {
    s.c0 = d.getScalar("c0");
  } else {
    const double coef = d.getScalarOr("coefSound", 10.0);
    s.c0 = coef * std::sqrt(phys.g.norm() * Hmax);
  }
  if (!(s.c0 > 0))
    d.error(d.found("c0") ? "c0" : "coefSound",
            "the speed of sound must be positive (give c0, or coefSound with fluid in the case)");
  return s;
}

}  // namespace sph
