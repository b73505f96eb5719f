#pragma once
// Time integration of the particle ODEs dr/dt = v, dv/dt = a, drho/dt = D (fluid), with
// boundary particles (types 1-3) carried by their prescribed velocity (set from outside: the
// paddle hook) and their density from continuity, clamped at rho0 from below (as
// DualSPHysics does, so that walls never pull fluid in).
//
// step() calls evaluate(extra) for each force evaluation it needs; `extra` bounds how far any
// particle has moved since the step began, so that the caller can re-sort its neighbour
// list first (and then calls reorder() so that the scratch follows the store's new order).
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "particles/ParticleStore.hpp"
#include "sph/ForceModel.hpp"
#include "sph/SchemeSettings.hpp"

namespace sph {

class CellList;

class Integrator {
 public:
  using Evaluate = std::function<void(double extraDisplacement)>;
  virtual ~Integrator() = default;
  static std::unique_ptr<Integrator> create(const SchemeSettings& s);

  virtual const char* name() const = 0;
  // Forgets any history (a new start or a restart).
  virtual void reset(const ParticleStore& ps) = 0;
  // Advances the store by dt; `rates` receives each evaluation's results.
  virtual void step(ParticleStore& ps, Rates& rates, double dt, const Evaluate& evaluate) = 0;
  // Puts the store back to its state at the start of the last step (positions, velocities,
  // densities); the caller then recomputes pressure. Valid until the next step or reset.
  virtual void restore(ParticleStore& ps) const = 0;
  // Keeps scratch arrays in step with the store: after a re-sort, after an erase.
  virtual void reorder(const CellList& cells) = 0;
  virtual void erase(const std::vector<std::uint8_t>& flags) = 0;
  // The time of evaluation k (0, 1, ...) of a step, from the step's start.
  virtual double evaluationTime(int k, double dt) const = 0;
  // max over particles of |r^{n+1} - r^n| in the last step.
  double stepDisplacement() const { return stepDisplacement_; }
  // Particle shifting: the most a shift may move a particle in one step [m].
  void setShiftLimit(double d) { shiftLimit_ = d; }

 protected:
  explicit Integrator(double rho0) : rho0_(rho0) {}
  double rho0_;
  double stepDisplacement_ = 0;
  double shiftLimit_ = 0;
  // Moves particle i by dt times its shift rate, the move's length capped at `limit`.
  static void shift(const Rates& r, std::size_t i, double dt, double limit, double& x, double& y, double& z) {
    double d[3] = {dt * r.sx[i], dt * r.sy[i], dt * r.sz[i]};
    const double len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double f = len2 > limit * limit ? limit / std::sqrt(len2) : 1.0;
    x += f * d[0];
    y += f * d[1];
    z += f * d[2];
  }
};

}  // namespace sph
