#pragma once
// Symplectic position-Verlet predictor-corrector (DualSPHysics), two force evaluations a step:
//   predictor  v^{n+1/2} = v^n + dt/2 a^n,  r^{n+1/2} = r^n + dt/2 v^n,  rho^{n+1/2} = rho^n + dt/2 D^n
//   corrector  v^{n+1} = v^n + dt a^{n+1/2},  r^{n+1} = r^n + dt/2 (v^n + v^{n+1}),
//              rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(D^{n+1/2}/rho^{n+1/2}) dt.
#include "sph/integrators/Integrator.hpp"

namespace sph {

class Symplectic final : public Integrator {
 public:
  explicit Symplectic(double rho0) : Integrator(rho0) {}
  const char* name() const override { return "symplectic"; }
  double evaluationTime(int k, double dt) const override {
    return k == 0 ? 0.0 : 0.5 * dt;
  }  // a^n, a^{n+1/2}
  void reset(const ParticleStore&) override {}
  void step(ParticleStore& ps, Rates& rates, double dt, const Evaluate& evaluate) override;
  void restore(ParticleStore& ps) const override;
  void reorder(const CellList& cells) override;
  void erase(const std::vector<std::uint8_t>& flags) override;

 private:
  // State at the start of the step (r^n, v^n, rho^n).
  std::vector<double> x0_, y0_, z0_;
  std::vector<real> vx0_, vy0_, vz0_, rho0n_;
  std::vector<double> bufD_;
  std::vector<real> bufR_;
};

}  // namespace sph
