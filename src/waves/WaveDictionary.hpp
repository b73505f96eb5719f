#pragma once
// A target regular wave and its ramp read from a dictionary (a `constant/waveProperties`
// entry, or a function object's), so the wave maker and post-processing name waves alike:
//
//   height 0.12;        // H [m]
//   period 1.2;         // T [s]
//   depth  0.5;         // still-water depth d [m]
//   order  2;           // 1 | 2 (Stokes order; default 2)
//   phase  0;           // [rad], theta = k x - omega t + phase (default 0)
//   ramp   halfCosine;  // none | halfCosine | tanh (default halfCosine)
//   rampTime 2.4;       // [s] (default 2 periods)
//   stopTime 6;         // [s] a wave train: wound down over [stopTime - rampTime, stopTime] (default: none)
//
// g and rho come from the caller (constant/physicalProperties). Errors name file, line, key.
#include "core/Dictionary.hpp"
#include "waves/Ramp.hpp"
#include "waves/StokesWave.hpp"

namespace sph::waves {

inline constexpr double defaultRampPeriods = 2;

StokesParameters readStokesParameters(const Dictionary& dict, double g = 9.81, double rho = 1000);
Ramp readRamp(const Dictionary& dict, double period);

}  // namespace sph::waves
