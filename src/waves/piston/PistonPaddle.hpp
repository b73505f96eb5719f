#pragma once
// Piston wave maker of push plates (paper §2.3.2, Eq. 16; DESIGN §5). The paddle particles
// (type 2) of the groups `patch` (2D: the group; 3D: its plates <patch>_0, <patch>_1, ...
// made by setupCase) move in x with, per plate i,
//   U_i(t) = U_target(t) - (omega / m1) (eta_i(t) - eta_0(t)) - (X_i - X_target(t)) / tau
//   - U_target, X_target: the paddle motion of the target wave (PistonTransfer.hpp: Biesel,
//     with Madsen's second-order term for order 2), ramped in;
//   - the second term is the active absorption of Eq. 16, U_i = omega/W (2 eta_0 - eta_i) with
//     W = m1 = H/S0, written as the target motion minus the part that answers the wave coming
//     back (equal for linear waves): eta_i is measured from the particles 2h in front of the
//     plate (the surfaceElevation method), eta_0 is the ramped target elevation there (the
//     paper takes both at the plate; the gauge must stand off the boundary particles, so the
//     target is taken at the gauge too, which keeps them in phase);
//     The error eta_i - eta_0 is high-passed (its mean over the last wave period taken off,
//     WindowMean.hpp) so that a steady offset of the measured level does not make the paddle
//     walk away: still water climbs the plate by up to dx/2 within the first 0.3 s (the walls'
//     repulsion; docs/waves.md), which a slow filter lets drive the paddle back by several cm.
//     The absorption is ramped in with the wave maker (its ramp-up, not a wave train's stop).
//   - the third term keeps the paddle's mean position from drifting over long runs (absorbing
//     a wave set-up or round-off): a weak pull to the target trajectory with time constant
//     tau = `driftTime` (default 4 periods; 0: off): at the wave frequency it changes the
//     motion by 1/(omega tau) = 4 %.
// Keys (besides the target wave's, WaveDictionary.hpp):
//   patch paddle; activeAbsorption yes; stillWaterLevel 0.5 (default: depth, bed at z = 0);
//   driftTime 24; gaugeOffset 0.045 (default 2h);
//   writeInterval 0.01: the motion log postProcessing/NAME/<startTime>/paddle.dat, per plate the
//   displacement X, velocity U, measured eta_i, target eta_0 and high-passed error (0: no log).
#include <fstream>
#include <memory>
#include <vector>

#include "functionObjects/FunctionObject.hpp"
#include "waves/PistonTransfer.hpp"
#include "waves/WaveMaker.hpp"
#include "waves/piston/WindowMean.hpp"

namespace sph {

class PistonPaddle final : public WaveMaker {
 public:
  PistonPaddle(const std::string& name, const Dictionary& dict, const WaveMakerContext& ctx);
  void prescribe(ParticleStore& ps, double t, double dt) override;
  std::string stateText() const override;
  void readState(const Dictionary& d) override;

  const waves::PistonWaveMaker& maker() const { return maker_; }
  double displacement(std::size_t plate) const { return X_[plate]; }
  double lastMeasured(std::size_t plate) const { return eta_[plate]; }

 private:
  void findPlates(const ParticleStore& ps);
  void log(double t, const std::vector<double>& U, const std::vector<double>& eta0,
           const std::vector<double>& error);

  WaveMakerContext ctx_;
  waves::PistonWaveMaker maker_;
  waves::Ramp ramp_;
  std::string patch_, patchFile_;
  int patchLine_ = 0;
  bool absorb_ = true;
  double stillWaterLevel_ = 0, driftTime_ = 0, gaugeOffset_ = 0, omegaOverM1_ = 0;
  bool located_ = false;
  std::vector<int> plateOfGroup_;             // per group index: plate number or -1
  std::vector<double> front_, yc_;            // per plate: front face x at rest, centre y
  std::vector<double> X_, eta_;               // per plate: displacement from rest, last measured eta
  std::vector<waves::WindowMean> errorMean_;  // per plate: mean of eta_i - eta_0 over a period
  bool logs_ = true;                          // writeInterval > 0
  SampleSchedule logSchedule_;
  std::unique_ptr<std::ofstream> log_;
};

}  // namespace sph
