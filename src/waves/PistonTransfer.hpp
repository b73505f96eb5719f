#pragma once
// Piston wave maker (formulas.md (b)): the paddle motion that makes a target regular wave.
//   Biesel & Suquet (1951) transfer function: H / S0 = m1 = 4 sinh^2 kd / (2kd + sinh 2kd)
//   Madsen (1971) second-order paddle motion (DualSPHysics wiki 3.9.2):
//     X(t) = (S0/2) sin(omega t + delta)
//          + H^2/(32 d) (3 cosh kd / sinh^3 kd - 2/m1) sin(2 omega t + 2 delta)
// The paddle's mean position is x = 0, so the target StokesWave (theta = k x - omega t + phase)
// is measured from it: delta = -phase (a paddle velocity in phase with the wave's u at x = 0).
// Ramp r(t) (Ramp.hpp): the first-order motion is multiplied by r, the second-order one by
// r^2 (it scales with H^2); the velocity is the exact time derivative of that displacement.
#include "waves/Ramp.hpp"
#include "waves/StokesWave.hpp"

namespace sph::waves {

// m1 = H/S0 of a piston in depth d at wavenumber k (formulas.md (b)).
double pistonHeightToStroke(double k, double depth);

class PistonWaveMaker {
 public:
  // target.order 1: sinusoidal paddle; 2: with Madsen's 2-omega correction.
  explicit PistonWaveMaker(const StokesParameters& target, const Ramp& ramp = {});

  const StokesWave& target() const { return wave_; }
  double heightToStroke() const { return m1_; }                      // m1
  double stroke() const { return wave_.parameters().height / m1_; }  // S0, peak to peak
  double secondOrderAmplitude() const { return x2_; }                // of sin(2 omega t + 2 delta)
  // Madsen's validity (DualSPHysics warns): H L^2 / d^3 < 8 pi^2 / 3.
  double madsenParameter() const;
  static double madsenLimit();
  bool madsenValid() const { return madsenParameter() < madsenLimit(); }

  double displacement(double t) const;  // X(t) [m] from the mean position
  double velocity(double t) const;      // dX/dt [m/s]

 private:
  StokesWave wave_;
  Ramp ramp_;
  double m1_ = 0, x2_ = 0;
};

}  // namespace sph::waves
