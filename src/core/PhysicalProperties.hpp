#pragma once
// constant/physicalProperties (rho0, nu, g) and the reference speed of sound of the Tait
// equation of state (Eq. 10), shared by setupCase (hydrostatic initial density) and the solver.
#include "core/Dictionary.hpp"

namespace sph {

struct PhysicalProperties {
  double rho0 = 1000;      // reference density [kg/m³]
  double nu = 1e-6;        // laminar kinematic viscosity [m²/s]
  Vec3 g{0, 0, -9.81};     // gravity [m/s²]
  static PhysicalProperties read(const Dictionary& d);
};

// c0 from constant/sphProperties: `c0 X;` given, or `coefSound C;` times √(g·Hmax)
// (Hmax: the tallest fluid column at set-up). Also the exponent `gamma` (default 7).
struct SoundSpeed {
  double c0 = 0, gamma = 7;
  static SoundSpeed read(const Dictionary& sphProperties, const PhysicalProperties& phys, double Hmax);
};

}  // namespace sph
