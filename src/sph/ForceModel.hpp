#pragma once
// What one force evaluation reads and writes, and the interface of a compiled pair-loop
// combination (DESIGN §9, tier 2: the loop is a template; this is its one virtual call per
// evaluation).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/Types.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/TaitEOS.hpp"

namespace sph {

class CellList;
class GhostExchange;

// Rates per particle, in store order: acceleration (fluid, gravity included; zero for
// boundary particles) and density rate (all particles).
struct Rates {
  std::vector<real> ax, ay, az, drho;
  // Particle shifting only (src/sph/shifting): dr/dt of the shift, filled by an evaluation
  // made with wantShift set (the integrator's last one of the step); empty otherwise.
  std::vector<real> sx, sy, sz;
  bool wantShift = false;
  void resize(std::size_t n) {
    ax.resize(n);
    ay.resize(n);
    az.resize(n);
    drho.resize(n);
  }
};

// Reductions the time step needs (exact under any thread count: max only).
struct ForceStats {
  double maxAccel2 = 0;  // max over fluid of |a|^2
  double maxMu = 0;      // max over pairs in support of |u_ij . r_ij| / (r_ij^2 + eta^2)
  double maxNuT = 0;     // SPS: max eddy viscosity nu_t over fluid (Eq. 9), for the viscous limit
  std::uint64_t correctionFallbacks = 0;  // CSPM: fluid particles left uncorrected (ill-conditioned L)
};

// Constants of the pair terms, from SchemeSettings.
struct PairParams {
  int dim = 3;
  double h = 0, dx = 0;
  TaitEOS eos;
  std::array<double, 3> g{0, 0, -9.81};
  double nu0 = 1e-6, alpha = 0, delta = 0, beta = 0.7;
  bool modifiedDBC = true;
  bool wallDensityFromPressure = false;  // modified DBC: boundary density from Eq. 13's pressure
  bool ghostNodeDBC = false;             // boundary density from the mirrored ghost node
  double ghostMinDeterminant = 1e-3;     // ghost node: first order above this |det A|
  double skin = 0;                       // absolute skin s of the cell list [m]: cells are 2h + s
  // CSPM (Eq. 4): fallback to the plain gradient below this det L or above this condition.
  double cspmMinDeterminant = 0.5, cspmMaxCondition = 25;
  bool cspmContinuity = false;
  bool cspmWallMean = true;  // symmetricCSPM: fluid-boundary pairs (L_i^{-1} + I)/2, else L_i^{-1}
  bool cspmRegion = false;   // correct only fluid particles inside [cspmRegionMin, cspmRegionMax]
  std::array<double, 3> cspmRegionMin{0, 0, 0}, cspmRegionMax{0, 0, 0};
  // SPS (Eq. 8-9): Smagorinsky constant, von Karman constant, Yoshizawa's C_I.
  double smagorinskyCs = 0.1, vonKarman = 0.4, spsCI = 0.0066;
  // Fickian shifting (src/sph/shifting/FickianShifting.hpp): coefficient A, free-surface div r.
  bool shifting = false;
  double shiftingCoefficient = 2, shiftingFreeSurface = 2.75;
};

class ForceModel {
 public:
  virtual ~ForceModel() = default;
  // Pressure from density (Eq. 10) for every particle, boundary pressure (modified DBC,
  // Eq. 13-15), then continuity (Eq. 11) and momentum (Eq. 12) over the cell list, which
  // must match the store's order. Writes ps.p and the rates of owned particles; with a
  // decomposition, ghosts' boundary pressures come from their owners (halo, between passes).
  virtual ForceStats compute(ParticleStore& ps, const CellList& cells, Rates& rates,
                             GhostExchange* halo = nullptr) = 0;
  // A moving frame's acceleration a for the next compute(): hydrostatic extrapolations use the
  // body force g - a there (the fluid's acceleration still gets g; the frame's term adds -a).
  void setFrameAcceleration(const std::array<double, 3>& a) { frameAccel_ = a; }

 protected:
  std::array<double, 3> frameAccel_{0, 0, 0};
};

}  // namespace sph
