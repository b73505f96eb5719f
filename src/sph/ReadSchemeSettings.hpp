#pragma once
// Maps constant/sphProperties and constant/physicalProperties onto SchemeSettings (DESIGN §4).
// Every model is a word with its valid choices; errors name the file, line and key.
//
//   kernel WendlandC2;  hCoef 1.5;  c0 30; | coefSound 10;  gamma 7;  precision single;
//   viscosity { type laminar; }  | { type artificial; alpha 0.01; }
//   densityDiffusion { type none; } | { type MolteniColagrossi; delta 0.1; } | Fourtakas
//   boundary { type modifiedDBC; beta 0.7; } | { type DBC; } | { type ghostNodeDBC; minDeterminant 1e-3; }
//   timeIntegration { type symplectic; cflNumber 0.2; } | { type verlet; verletSteps 40; }
//   kernelCorrection none; | CSPM; | symmetricCSPM; | { type CSPM; minDeterminant 0.5; maxCondition 25; }
//   turbulence none; | SPS; | { type SPS; Cs 0.1; kappa 0.4; CI 0.0066; }
//   neighbourSkin 0.04;  densityBounds (0.5 1.5);
#include "core/Dictionary.hpp"
#include "core/PhysicalProperties.hpp"
#include "sph/SchemeSettings.hpp"

namespace sph {

// dimension, dx come from the particle file; Hmax (tallest fluid column at set-up) sets c0
// when sphProperties gives coefSound rather than c0.
SchemeSettings readSchemeSettings(const Dictionary& sphProperties, const PhysicalProperties& phys,
                                  int dimension, double dx, double Hmax);

}  // namespace sph
