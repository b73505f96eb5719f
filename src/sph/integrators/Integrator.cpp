#include "sph/integrators/Integrator.hpp"

#include "sph/integrators/Symplectic.hpp"
#include "sph/integrators/Verlet.hpp"

namespace sph {

std::unique_ptr<Integrator> Integrator::create(const SchemeSettings& s) {
  std::unique_ptr<Integrator> integrator;
  if (s.integrator == IntegratorType::verlet)
    integrator = std::make_unique<Verlet>(s.rho0, s.verletSteps);
  else
    integrator = std::make_unique<Symplectic>(s.rho0);
  integrator->setShiftLimit(0.1 * s.dx);  // DualSPHysics's limit per step
  return integrator;
}

}  // namespace sph
