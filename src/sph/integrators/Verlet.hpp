#pragma once
// Verlet scheme (Monaghan 1994, as in DualSPHysics), one force evaluation a step:
//   v^{n+1} = v^{n-1} + 2 dt a^n,  r^{n+1} = r^n + dt v^n + dt^2/2 a^n,  rho^{n+1} = rho^{n-1} + 2 dt D^n,
// and every verletSteps steps (and the first) an Euler step v^{n+1} = v^n + dt a^n,
// rho^{n+1} = rho^n + dt D^n, which re-couples the odd and even sequences (keep verletSteps even:
// odd counts make the scheme first order).
#include "sph/integrators/Integrator.hpp"

namespace sph {

class Verlet final : public Integrator {
 public:
  Verlet(double rho0, int verletSteps) : Integrator(rho0), verletSteps_(verletSteps) {}
  const char* name() const override { return "verlet"; }
  double evaluationTime(int, double) const override { return 0.0; }
  void reset(const ParticleStore& ps) override;
  void step(ParticleStore& ps, Rates& rates, double dt, const Evaluate& evaluate) override;
  void restore(ParticleStore& ps) const override;
  void reorder(const CellList& cells) override;
  void erase(const std::vector<std::uint8_t>& flags) override;

 private:
  int verletSteps_;
  int counter_ = 0;  // steps since the last Euler step; 0 forces one
  // v^{n-1}, rho^{n-1} (history); after a step they hold v^n, rho^n (for restore).
  std::vector<real> vxm_, vym_, vzm_, rhom_;
  std::vector<double> x0_, y0_, z0_;  // r^n, for restore
  std::vector<double> bufD_;
  std::vector<real> bufR_;
};

}  // namespace sph
