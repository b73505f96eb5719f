#include "sph/ReadSchemeSettings.hpp"

#include <cmath>
#include <string>

namespace sph {

namespace {

// `what` names the model in the message: "Unknown viscosity 'x'; valid: laminar artificial".
template <class E, std::size_t N>
E choose(const Dictionary& d, const std::string& key, const E (&values)[N], E def, const std::string& what) {
  std::vector<std::string> names;
  for (E v : values) names.emplace_back(toName(v));
  const std::string w = d.getWordOr(key, toName(def));
  for (E v : values)
    if (w == toName(v)) return v;
  d.error(key, "Unknown " + what + " '" + w + "'; valid: " + joinNames(names));
}

// A model given either as `key { type T; ... }` or as `key T;`.
template <class E, std::size_t N>
E chooseModel(const Dictionary& d, const std::string& key, const E (&values)[N], E def,
              const Dictionary*& sub) {
  sub = d.isDict(key) ? d.subDictPtr(key) : nullptr;
  if (sub) return choose(*sub, "type", values, def, key);
  return choose(d, key, values, def, key);
}

double positive(const Dictionary& d, const std::string& key, double def, bool allowZero = false) {
  const double v = d.getScalarOr(key, def);
  if (!(allowZero ? v >= 0 : v > 0) || !std::isfinite(v))
    d.error(key, std::string("expected a number ") + (allowZero ? ">= 0" : "> 0"));
  return v;
}

}  // namespace

SchemeSettings readSchemeSettings(const Dictionary& d, const PhysicalProperties& phys, int dimension,
                                  double dx, double Hmax) {
  SchemeSettings s;
  s.dimension = dimension;
  s.dx = dx;
  s.kernel = choose(d, "kernel", {KernelType::WendlandC2, KernelType::cubicSpline}, s.kernel, "kernel");
  s.hCoef = positive(d, "hCoef", s.hCoef);
  s.precision =
      choose(d, "precision", {PairPrecision::single, PairPrecision::double_}, s.precision, "precision");
  const SoundSpeed snd = SoundSpeed::read(d, phys, Hmax);
  s.c0 = snd.c0;
  s.gamma = snd.gamma;
  if (!(s.gamma >= 1)) d.error("gamma", "expected a Tait exponent >= 1");
  s.rho0 = phys.rho0;
  s.nu0 = phys.nu;
  s.gravity = {phys.g.x(), dimension == 2 ? 0.0 : phys.g.y(), phys.g.z()};

  const Dictionary* sub = nullptr;
  s.viscosity =
      chooseModel(d, "viscosity", {ViscosityType::laminar, ViscosityType::artificial}, s.viscosity, sub);
  if (sub && s.viscosity == ViscosityType::artificial) s.alpha = positive(*sub, "alpha", s.alpha, true);

  s.densityDiffusion = chooseModel(d, "densityDiffusion",
                                   {DensityDiffusionType::none, DensityDiffusionType::MolteniColagrossi,
                                    DensityDiffusionType::Fourtakas, DensityDiffusionType::Antuono},
                                   s.densityDiffusion, sub);
  if (sub && s.densityDiffusion != DensityDiffusionType::none)
    s.delta = positive(*sub, "delta", s.delta, true);

  s.boundary =
      chooseModel(d, "boundary", {BoundaryType::modifiedDBC, BoundaryType::DBC, BoundaryType::ghostNodeDBC},
                  s.boundary, sub);
  if (sub && s.boundary == BoundaryType::ghostNodeDBC)
    s.ghostMinDeterminant = positive(*sub, "minDeterminant", s.ghostMinDeterminant);
  if (sub && s.boundary == BoundaryType::modifiedDBC) {
    s.beta = sub->getScalarOr("beta", s.beta);
    if (!(s.beta >= 0 && s.beta <= 1)) sub->error("beta", "expected a blending factor in [0, 1] (Eq. 13)");
    s.wallDensityFromPressure = sub->getBoolOr("densityFromPressure", s.wallDensityFromPressure);
  }

  s.integrator = chooseModel(d, "timeIntegration", {IntegratorType::symplectic, IntegratorType::verlet},
                             s.integrator, sub);
  if (sub) {
    s.cflNumber = sub->getScalarOr("cflNumber", s.cflNumber);
    if (!(s.cflNumber > 0 && s.cflNumber <= 1)) sub->error("cflNumber", "expected a number in (0, 1]");
    if (s.integrator == IntegratorType::verlet) {
      s.verletSteps = int(sub->getLabelOr("verletSteps", s.verletSteps));
      // Odd counts alternate the parity of the restarted sequence and drop the scheme to first
      // order (measured in tests/unit/sph/IntegratorTest.cpp).
      if (s.verletSteps < 2 || s.verletSteps % 2 != 0)
        sub->error("verletSteps", "expected an even whole number >= 2 (odd counts make Verlet first order)");
    }
  }

  s.neighbourSkin = d.getScalarOr("neighbourSkin", s.neighbourSkin);
  if (!(s.neighbourSkin >= 0 && s.neighbourSkin <= 1))
    d.error("neighbourSkin", "expected a fraction of the cell size 2h in [0, 1]");
  if (d.found("densityBounds")) {
    const auto b = d.getScalarList("densityBounds");
    if (b.size() != 2 || !(b[0] > 0 && b[0] < 1 && b[1] > 1))
      d.error("densityBounds", "expected (min max) as fractions of rho0 with 0 < min < 1 < max");
    s.rhoMinFactor = b[0];
    s.rhoMaxFactor = b[1];
  }
  // CSPM, Eq. 3-4: `kernelCorrection CSPM;` or
  // { type CSPM; minDeterminant 0.5; maxCondition 25; continuity no; region {...} } (or symmetricCSPM)
  s.kernelCorrection = chooseModel(
      d, "kernelCorrection",
      {KernelCorrectionType::none, KernelCorrectionType::CSPM, KernelCorrectionType::symmetricCSPM},
      s.kernelCorrection, sub);
  if (sub && s.kernelCorrection == KernelCorrectionType::none)
    for (const char* key : {"minDeterminant", "maxCondition", "continuity", "wallMean", "region"})
      if (sub->found(key))
        sub->error(key, std::string("only with type CSPM or symmetricCSPM: type none corrects nothing, so ") +
                            key + " would be ignored");
  if (sub && s.kernelCorrection != KernelCorrectionType::none) {
    s.cspmMinDeterminant = positive(*sub, "minDeterminant", s.cspmMinDeterminant, true);
    s.cspmMaxCondition = positive(*sub, "maxCondition", s.cspmMaxCondition);
    s.cspmContinuity = sub->getBoolOr("continuity", s.cspmContinuity);
    if (s.kernelCorrection == KernelCorrectionType::symmetricCSPM)
      s.cspmWallMean = sub->getBoolOr("wallMean", s.cspmWallMean);
    else if (sub->found("wallMean"))
      sub->error("wallMean", "only with type symmetricCSPM (CSPM uses L_i^{-1} in every pair)");
    // region { min (x y z); max (x y z); }: only the fluid inside is corrected (2D: x and z)
    if (sub->found("region")) {
      if (!sub->isDict("region"))
        sub->error("region", "expected a dictionary: region { min (x y z); max (x y z); }");
      const Dictionary& r = sub->subDict("region");
      const Vec3 lo = r.getVector("min"), hi = r.getVector("max");
      for (int c = 0; c < 3; ++c)
        if (!(lo[c] < hi[c]) && (dimension == 3 || c != 1))
          r.error("max", "expected max > min in every component of the region (x, y, z; 2D: x, z)");
      s.cspmRegion = true;
      s.cspmRegionMin = {lo.x(), lo.y(), lo.z()};
      s.cspmRegionMax = {hi.x(), hi.y(), hi.z()};
    }
  }
  // SPS, Eq. 8-9: `turbulence SPS;` or { type SPS; Cs 0.1; kappa 0.4; CI 0.0066; }
  s.turbulence = chooseModel(d, "turbulence", {TurbulenceType::none, TurbulenceType::SPS}, s.turbulence, sub);
  if (sub && s.turbulence == TurbulenceType::SPS) {
    s.smagorinskyCs = positive(*sub, "Cs", s.smagorinskyCs, true);
    s.vonKarman = positive(*sub, "kappa", s.vonKarman, true);
    s.spsCI = positive(*sub, "CI", s.spsCI, true);
  }
  // Particle shifting: `shifting fickian;` or { type fickian; coefficient 2; freeSurface 2.75; }
  s.shifting = chooseModel(d, "shifting", {ShiftingType::none, ShiftingType::fickian}, s.shifting, sub);
  if (sub && s.shifting == ShiftingType::none)
    for (const char* key : {"coefficient", "freeSurface"})
      if (sub->found(key))
        sub->error(key, std::string("only with type fickian: type none shifts nothing, so ") + key +
                            " would be ignored");
  if (sub && s.shifting == ShiftingType::fickian) {
    s.shiftingCoefficient = positive(*sub, "coefficient", s.shiftingCoefficient, true);
    if (sub->found("freeSurface")) {
      s.shiftingFreeSurface = sub->getScalar("freeSurface");
      if (!(s.shiftingFreeSurface > 0 && s.shiftingFreeSurface <= dimension))
        sub->error("freeSurface", "expected div r's threshold in (0, " + std::to_string(dimension) + "] (" +
                                      std::to_string(dimension) + " in a full kernel support)");
    }
  }
  return s;
}

}  // namespace sph
