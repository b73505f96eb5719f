#include "waves/WaveDictionary.hpp"

#include <limits>

namespace sph::waves {

StokesParameters readStokesParameters(const Dictionary& dict, double g, double rho) {
  StokesParameters p;
  p.height = dict.getScalar("height");
  if (!(p.height >= 0)) dict.error("height", "expected a wave height H >= 0 [m]");
  p.period = dict.getScalar("period");
  if (!(p.period > 0)) dict.error("period", "expected a wave period T > 0 [s]");
  p.depth = dict.getScalar("depth");
  if (!(p.depth > 0)) dict.error("depth", "expected a still-water depth d > 0 [m]");
  const label order = dict.getLabelOr("order", 2);
  if (order != 1 && order != 2) dict.error("order", "expected the Stokes order 1 or 2");
  p.order = int(order);
  p.phase = dict.getScalarOr("phase", 0.0);
  p.g = g;
  p.rho = rho;
  // Sorensen's limit (no secondary crest in the trough) is a property of the wave: say so.
  const StokesWave wave(p);
  if (p.order == 2 && p.height / wave.wavelength() > wave.steepnessLimit())
    dict.error("height", "H/L = " + std::to_string(p.height / wave.wavelength()) +
                             " exceeds the second-order Stokes limit " +
                             std::to_string(wave.steepnessLimit()) + " (a secondary crest in the trough)");
  return p;
}

Ramp readRamp(const Dictionary& dict, double period) {
  const std::string type = dict.getChoiceOr("ramp", Ramp::names(), "halfCosine");
  const double time = dict.getScalarOr("rampTime", defaultRampPeriods * period);
  if (!(time >= 0)) dict.error("rampTime", "expected a ramp time >= 0 [s]");
  const double stop = dict.getScalarOr("stopTime", std::numeric_limits<double>::infinity());
  if (!(stop >= 2 * time))
    dict.error("stopTime",
               "expected the end of a wave train >= twice rampTime, " + std::to_string(2 * time) + " [s]");
  return Ramp(Ramp::typeFromName(type), time, stop);
}

}  // namespace sph::waves
