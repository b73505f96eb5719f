#include "sph/integrators/Integrator.hpp"

#include "sph/integrators/Symplectic.hpp"
#include "sph/integrators/Verlet.hpp"

namespace sph {

std::unique_ptr<Integrator> Integrator::create(const SchemeSettings& s) {
  if (s.integrator == IntegratorType::verlet) return std::make_unique<Verlet>(s.rho0, s.verletSteps);
  return std::make_unique<Symplectic>(s.rho0);
}

}  // namespace sph
