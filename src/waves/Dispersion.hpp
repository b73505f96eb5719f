#pragma once
// Linear dispersion relation of surface gravity waves in finite depth (formulas.md (a)):
//   omega^2 = g k tanh(k d)
// solved for k by Newton from the explicit start of Fenton & McKee (1990). Used by the Stokes
// waves, the piston wave maker and the reflection analysis.
namespace sph::waves {

inline constexpr double standardGravity = 9.81;  // [m/s2], formulas.md's check values

// Wavenumber k [rad/m] of angular frequency omega [rad/s] in depth d [m] (d > 0, omega >= 0);
// converged to machine precision. omega = 0 gives k = 0.
double wavenumber(double omega, double depth, double g = standardGravity);
// The same from the period T [s].
double wavenumberFromPeriod(double period, double depth, double g = standardGravity);
// Wavelength L = 2 pi / k [m].
double wavelength(double period, double depth, double g = standardGravity);
// omega(k) = sqrt(g k tanh kd), the relation read forwards.
double angularFrequency(double k, double depth, double g = standardGravity);

}  // namespace sph::waves
