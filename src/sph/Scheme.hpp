#pragma once
// Run-time facade of the WCSPH scheme (DESIGN §4, §9): picks the compiled pair-loop
// combination for the settings, owns the neighbour list and the integrator, and advances a
// ParticleStore step by step.
//
//   auto scheme = Scheme::create(settings);   // FatalError listing builtCombinations() if not built
//   scheme->initialise(ps);                    // sorts ps, p from rho, one force evaluation
//   double dt = std::min(deltaT0, scheme->stableDeltaT());
//   while (...) dt = std::min(scheme->step(ps, t, dt), ...), t += dt_used;
//
// The store is re-ordered (sorted by cell) from time to time: do not keep indices across
// calls; identify particles by id. Paddle (type 2) and other boundary particles move with the
// velocity the caller stores in vx, vy, vz before each step. If the caller moves or adds
// particles itself, it calls invalidateNeighbours().
//
// MPI runs (DESIGN §6): setHalo() before initialise(). The store then holds this process's
// particles followed by ghosts (ps.ghosts); only owned particles are advanced and checked.
// Re-sorts happen at the start of a step, together with migration and a new halo plan, and
// every process takes the same decisions (dt, re-sort, blow-up) from global reductions.
//
// Blow-up: after each step every particle is checked (finite position, velocity, density;
// density within [rhoMinFactor, rhoMaxFactor] rho0). On failure the store is put back to the
// state at the start of the failing step (kept anyway by the integrator, so no extra copy)
// with p from rho, and ParticleBlowUp is thrown; call initialise() before stepping again.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "particles/ParticleStore.hpp"
#include "sph/CellList.hpp"
#include "sph/ForceModel.hpp"
#include "sph/ForceTerm.hpp"
#include "sph/GhostExchange.hpp"
#include "sph/ParticleBlowUp.hpp"
#include "sph/SchemeSettings.hpp"
#include "sph/integrators/Integrator.hpp"

namespace sph {

// Accumulated wall time per phase [s] and work counters.
struct SchemeTimings {
  double neighbourSearch = 0;  // cell build and re-sorting the store
  double forces = 0;           // EOS, boundary pressure, pair loops
  double integration = 0;      // updates, checks, removal (the rest of step())
  double communication = 0;    // halo updates, migration, reductions (MPI runs)
  std::uint64_t steps = 0, particleSteps = 0, evaluations = 0, sorts = 0;
  std::uint64_t correctionFallbacks = 0;  // CSPM: particle evaluations left uncorrected
  double total() const { return neighbourSearch + forces + integration + communication; }
  double nsPerParticleStep() const { return particleSteps ? 1e9 * total() / double(particleSteps) : 0; }
};

class Scheme {
 public:
  static std::unique_ptr<Scheme> create(const SchemeSettings& settings);
  // Names of the compiled combinations, as SchemeSettings::combinationName() spells them.
  static std::vector<std::string> builtCombinations();

  Scheme(const SchemeSettings& settings, std::unique_ptr<ForceModel> forces);
  ~Scheme();
  Scheme(const Scheme&) = delete;
  Scheme& operator=(const Scheme&) = delete;

  // Sorts the store by cell, computes p from rho (the caller gives the hydrostatic density)
  // and evaluates the forces once (stableDeltaT(), rates()). Throws FatalError on a bad state.
  void initialise(ParticleStore& ps);
  // Advances one step of dt from time t; returns the stable dt for the next step (the CFL,
  // force and viscous limits over this step's force evaluations, capped by maxDeltaT). Then
  // removes fluid particles outside the domain box (lastRemoved()). Throws ParticleBlowUp.
  double step(ParticleStore& ps, double t, double dt);

  double stableDeltaT() const { return stableDt_; }
  std::size_t lastRemoved() const { return lastRemoved_; }
  std::size_t totalRemoved() const { return totalRemoved_; }
  std::int64_t stepIndex() const { return stepIndex_; }  // steps completed
  const SchemeTimings& timings() const { return timings_; }
  void resetTimings() { timings_ = SchemeTimings{}; }
  const SchemeSettings& settings() const { return settings_; }
  const Rates& rates() const { return rates_; }
  const CellList& cellList() const { return cells_; }
  void invalidateNeighbours() { needSort_ = true; }
  // Decomposed run: the halo that connects this process to the others (not owned).
  void setHalo(GhostExchange* halo) { halo_ = halo; }
  // A further momentum term after each evaluation's pair loops (sponge layer; not owned).
  void addForceTerm(ForceTerm* term) { terms_.push_back(term); }
  // Decomposed run: ghosts take their owners' current state (for function objects after a
  // step). Collective: every process calls it.
  void updateGhosts(ParticleStore& ps);
  // Halo width: kernel support plus the cell list's skin, plus, with ghost-node walls, the
  // farthest mirror (twice the longest wall vector over all processes).
  double haloWidth() const { return 2.0 * prm_.h + prm_.skin + ghostReach_; }

  // One force evaluation of the current state (re-sorting if needed), the added terms taken at
  // time t: for tests, benchmarks.
  ForceStats evaluateForces(ParticleStore& ps, double t = 0);
  // The dt limit implied by one evaluation's reductions.
  double deltaTLimit(const ForceStats& st) const;

 private:
  void ensureNeighbours(ParticleStore& ps, double extraDisplacement, bool stepStart);
  std::size_t checkState(ParticleStore& ps);  // index of a bad particle, or ps.size()
  void reportBlowUp(ParticleStore& ps, double t, std::size_t bad);
  double maxAll(double v);
  void removeOutside(ParticleStore& ps);
  void eosAll(ParticleStore& ps, bool fluidOnly);

  SchemeSettings settings_;
  PairParams prm_;
  std::unique_ptr<ForceModel> forces_;
  std::unique_ptr<Integrator> integrator_;
  GhostExchange* halo_ = nullptr;
  std::vector<ForceTerm*> terms_;
  CellList cells_;
  Rates rates_;
  bool initialised_ = false, needSort_ = true;
  double dispSinceSort_ = 0;  // bound on any particle's displacement since the last sort
  double stableDt_ = 0, nuMax_ = 0, dtLast_ = 0;
  double ghostReach_ = 0;  // ghost-node walls: 2 max |toWall| [m]
  std::size_t lastRemoved_ = 0, totalRemoved_ = 0, outsideCount_ = 0;
  std::int64_t stepIndex_ = 0;
  SchemeTimings timings_;
  std::vector<real> rhoBuffer_;
};

}  // namespace sph
