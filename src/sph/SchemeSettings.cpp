#include "sph/SchemeSettings.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"

namespace sph {

namespace {
template <class E, std::size_t N>
E fromName(const std::string& word, const char* what, const E (&values)[N]) {
  std::vector<std::string> names;
  for (E v : values) {
    if (word == toName(v)) return v;
    names.emplace_back(toName(v));
  }
  throw FatalError("Unknown " + std::string(what) + " '" + word + "'; valid: " + joinNames(names));
}

void require(bool ok, const std::string& what) {
  if (!ok) throw FatalError("Invalid scheme settings: " + what);
}
}  // namespace

const char* toName(KernelType k) { return k == KernelType::WendlandC2 ? "WendlandC2" : "cubicSpline"; }
const char* toName(ViscosityType v) { return v == ViscosityType::laminar ? "laminar" : "artificial"; }
const char* toName(DensityDiffusionType d) {
  switch (d) {
    case DensityDiffusionType::none:
      return "none";
    case DensityDiffusionType::MolteniColagrossi:
      return "MolteniColagrossi";
    case DensityDiffusionType::Fourtakas:
      return "Fourtakas";
    case DensityDiffusionType::Antuono:
      return "Antuono";
  }
  return "?";
}
const char* toName(BoundaryType b) {
  switch (b) {
    case BoundaryType::modifiedDBC:
      return "modifiedDBC";
    case BoundaryType::DBC:
      return "DBC";
    case BoundaryType::ghostNodeDBC:
      return "ghostNodeDBC";
  }
  return "?";
}
const char* toName(KernelCorrectionType k) {
  switch (k) {
    case KernelCorrectionType::none:
      return "none";
    case KernelCorrectionType::CSPM:
      return "CSPM";
    case KernelCorrectionType::symmetricCSPM:
      return "symmetricCSPM";
  }
  return "?";
}
const char* toName(TurbulenceType t) { return t == TurbulenceType::SPS ? "SPS" : "none"; }
const char* toName(IntegratorType i) { return i == IntegratorType::symplectic ? "symplectic" : "verlet"; }
const char* toName(ShiftingType t) { return t == ShiftingType::fickian ? "fickian" : "none"; }
const char* toName(PairPrecision p) { return p == PairPrecision::single ? "single" : "double"; }

KernelType kernelFromName(const std::string& w) {
  return fromName(w, "kernel", {KernelType::WendlandC2, KernelType::cubicSpline});
}
ViscosityType viscosityFromName(const std::string& w) {
  return fromName(w, "viscosity", {ViscosityType::laminar, ViscosityType::artificial});
}
DensityDiffusionType densityDiffusionFromName(const std::string& w) {
  return fromName(w, "densityDiffusion",
                  {DensityDiffusionType::none, DensityDiffusionType::MolteniColagrossi,
                   DensityDiffusionType::Fourtakas, DensityDiffusionType::Antuono});
}
BoundaryType boundaryFromName(const std::string& w) {
  return fromName(w, "boundary", {BoundaryType::modifiedDBC, BoundaryType::DBC, BoundaryType::ghostNodeDBC});
}
IntegratorType integratorFromName(const std::string& w) {
  return fromName(w, "integrator", {IntegratorType::symplectic, IntegratorType::verlet});
}
PairPrecision precisionFromName(const std::string& w) {
  return fromName(w, "precision", {PairPrecision::single, PairPrecision::double_});
}

void SchemeSettings::validate() const {
  require(dimension == 2 || dimension == 3, "dimension must be 2 or 3");
  require(dx > 0 && std::isfinite(dx), "dx must be > 0");
  require(hCoef > 0, "hCoef must be > 0");
  require(rho0 > 0, "rho0 must be > 0");
  require(nu0 >= 0, "nu0 must be >= 0");
  require(c0 > 0 && std::isfinite(c0), "c0 must be > 0");
  require(gamma >= 1, "gamma must be >= 1");
  require(alpha >= 0, "alpha must be >= 0");
  require(delta >= 0, "delta must be >= 0");
  require(beta >= 0 && beta <= 1, "beta must be in [0, 1]");
  require(cspmMinDeterminant >= 0 && cspmMaxCondition > 0, "CSPM thresholds must be >= 0 and > 0");
  require(smagorinskyCs >= 0 && vonKarman >= 0 && spsCI >= 0, "SPS constants must be >= 0");
  require(shiftingCoefficient >= 0 && shiftingFreeSurface >= 0 && shiftingFreeSurface <= dimension,
          "shifting coefficient must be >= 0 and freeSurface in [0, dimension]");
  require(verletSteps >= 1, "verletSteps must be >= 1");
  require(cflNumber > 0 && cflNumber <= 1, "cflNumber must be in (0, 1]");
  require(maxDeltaT > 0, "maxDeltaT must be > 0");
  require(rhoMinFactor < 1 && rhoMaxFactor > 1, "density bounds must bracket rho0");
  require(neighbourSkin >= 0 && neighbourSkin <= 1, "neighbourSkin must be in [0, 1]");
  for (int d = 0; d < 3; ++d) require(domainMin[d] < domainMax[d], "domain min must be below max");
}

std::string SchemeSettings::combinationName() const {
  std::ostringstream os;
  os << dimension << "D " << toName(kernel) << ' ' << toName(viscosity) << ' ' << toName(densityDiffusion)
     << ' ' << toName(precision);
  if (kernelCorrection != KernelCorrectionType::none) os << ' ' << toName(kernelCorrection);
  if (turbulence != TurbulenceType::none) os << ' ' << toName(turbulence);
  return os.str();
}

}  // namespace sph
