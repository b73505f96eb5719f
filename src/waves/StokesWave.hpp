#pragma once
// Regular Stokes waves of first or second order in finite depth (formulas.md (a); Dean &
// Dalrymple 1991 ch. 11): surface elevation, velocity and pressure at (x, z, t), z upward
// from the still-water level (bed at z = -d), phase theta = k x - omega t + phase, the wave
// travelling towards +x. omega and k obey the linear dispersion relation at both orders.
namespace sph::waves {

enum class PressureKind {
  total,   // gauge pressure, hydrostatic part -rho g z included
  dynamic  // p + rho g z
};

struct StokesParameters {
  double height = 0;  // H [m], crest to trough of the first harmonic (a = H/2)
  double period = 0;  // T [s]
  double depth = 0;   // d [m]
  int order = 2;      // 1 or 2
  double phase = 0;   // [rad], added to theta
  double g = 9.81, rho = 1000;
};

class StokesWave {
 public:
  explicit StokesWave(const StokesParameters& p);  // FatalError on bad parameters

  const StokesParameters& parameters() const { return p_; }
  double k() const { return k_; }
  double omega() const { return omega_; }
  double wavelength() const;
  double celerity() const { return omega_ / k_; }
  double theta(double x, double t) const { return k_ * x - omega_ * t + p_.phase; }

  // Amplitude of the cos(2 theta) term of eta (0 at first order).
  double secondHarmonicAmplitude() const { return eta2_; }
  // Sorensen eq. 3.6: the largest H/L without a secondary crest in the trough.
  double steepnessLimit() const;

  double eta(double x, double t) const;
  double u(double x, double z, double t) const;  // horizontal velocity [m/s]
  double w(double x, double z, double t) const;  // vertical velocity [m/s]
  double pressure(double x, double z, double t, PressureKind kind = PressureKind::total) const;

 private:
  StokesParameters p_;
  double k_ = 0, omega_ = 0, eta2_ = 0;
};

}  // namespace sph::waves
