#pragma once
// Everything the WCSPH scheme needs (DESIGN §4). A plain struct: the caller maps
// constant/sphProperties and physicalProperties onto it; Scheme::create validates it.
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace sph {

enum class KernelType { WendlandC2, cubicSpline };
enum class ViscosityType { laminar, artificial };
enum class DensityDiffusionType { none, MolteniColagrossi, Fourtakas, Antuono };
enum class BoundaryType { modifiedDBC, DBC, ghostNodeDBC };
enum class KernelCorrectionType { none, CSPM, symmetricCSPM };  // Eq. 3-4; symmetricCSPM: (L_i^-1 + L_j^-1)/2
enum class TurbulenceType { none, SPS };                        // Eq. 8-9
enum class IntegratorType { symplectic, verlet };
enum class ShiftingType { none, fickian };  // src/sph/shifting/FickianShifting.hpp
// Arithmetic of the per-pair loop. Positions are float64 either way; in `single` the pair
// terms are formed in float from float64 position differences (as DualSPHysics does).
enum class PairPrecision { single, double_ };

struct SchemeSettings {
  int dimension = 3;   // 2: x-z plane, gravity along -z, y column 0
  double dx = 0;       // initial particle spacing [m]
  double hCoef = 1.5;  // h = hCoef dx
  KernelType kernel = KernelType::WendlandC2;

  double rho0 = 1000;  // reference density [kg/m3]
  double nu0 = 1e-6;   // laminar kinematic viscosity [m2/s], Eq. 7
  std::array<double, 3> gravity{0, 0, -9.81};
  double c0 = 0;     // speed of sound at rho0 [m/s]; >= 10 max speed (Eq. 10)
  double gamma = 7;  // Tait exponent, Eq. 10

  ViscosityType viscosity = ViscosityType::laminar;
  double alpha = 0.01;  // Monaghan artificial viscosity coefficient
  DensityDiffusionType densityDiffusion = DensityDiffusionType::none;
  double delta = 0.1;  // delta-SPH coefficient
  // CSPM (Eq. 4): the plain gradient where det L <= cspmMinDeterminant or the Frobenius
  // condition number of L exceeds cspmMaxCondition (src/sph/kernelCorrection/CSPM.hpp).
  KernelCorrectionType kernelCorrection = KernelCorrectionType::none;
  double cspmMinDeterminant = 0.5, cspmMaxCondition = 25;
  // The continuity equation with the corrected gradient too (off: the plain gradient, which
  // sees every approaching pair; corrected, particle noise compacts the fluid unseen).
  bool cspmContinuity = false;
  // symmetricCSPM: fluid-boundary pairs use (L_i^{-1} + I)/2 (yes) or the fluid's own L_i^{-1} (no).
  bool cspmWallMean = true;
  // CSPM / symmetricCSPM only inside this box (region { min (x y z); max (x y z); }), the plain
  // gradient outside: the correction near a body without the free surface far from it.
  bool cspmRegion = false;
  std::array<double, 3> cspmRegionMin{0, 0, 0}, cspmRegionMax{0, 0, 0};
  // SPS (Eq. 8-9): Smagorinsky Cs, von Karman kappa (Bradbrook limit), Yoshizawa C_I.
  TurbulenceType turbulence = TurbulenceType::none;
  double smagorinskyCs = 0.1, vonKarman = 0.4, spsCI = 0.0066;
  // Fickian particle shifting (Lind et al. 2012, Skillen et al. 2013): dr = -A h |u| dt grad C,
  // not where div r < shiftingFreeSurface (the free surface; 0: the dimension's default, 1.5 in
  // 2D, 2.75 in 3D). Run-time: a pass after the step's last force evaluation.
  ShiftingType shifting = ShiftingType::none;
  double shiftingCoefficient = 2, shiftingFreeSurface = 0;
  double shiftingThreshold() const {
    return shiftingFreeSurface > 0 ? shiftingFreeSurface : (dimension == 2 ? 1.5 : 2.75);
  }
  BoundaryType boundary = BoundaryType::modifiedDBC;
  double beta = 0.7;  // modified DBC blending, Eq. 13
  // Modified DBC: after Eq. 13 the boundary particle's density is set from its pressure
  // (Tait inverted, not below rho0), so its own EOS pressure p'_k does not keep the
  // compression of earlier impacts.
  bool wallDensityFromPressure = false;
  // Ghost-node DBC (English et al. 2022): a boundary particle's density is interpolated at its
  // mirror across the wall, first order where the moment matrix's |det| >= this, else by
  // Shepard (src/boundary/GhostNodeBoundary.hpp).
  double ghostMinDeterminant = 1e-3;

  IntegratorType integrator = IntegratorType::symplectic;
  int verletSteps = 40;  // Verlet: an Euler step every verletSteps steps
  double cflNumber = 0.2;
  double maxDeltaT = std::numeric_limits<double>::infinity();

  // Fluid particles leaving this box are removed after each step (2D: y is ignored).
  std::array<double, 3> domainMin{-std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity()};
  std::array<double, 3> domainMax{std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::infinity()};
  // Density sanity bounds as fractions of rho0: outside [rhoMin, rhoMax] rho0 is a blow-up.
  double rhoMinFactor = 0.5, rhoMaxFactor = 1.5;

  // Neighbour search: cells of 2h (1 + neighbourSkin); the sorted order and cells are kept
  // until some particle may have moved half the skin (then re-sorted). 0: re-sort before
  // every force evaluation.
  double neighbourSkin = 0.04;
  PairPrecision precision = PairPrecision::single;

  double h() const { return hCoef * dx; }
  double B() const { return c0 * c0 * rho0 / gamma; }  // Eq. 10
  // Throws FatalError naming the first bad value.
  void validate() const;
  // The name of the compiled pair-loop combination these settings need,
  // e.g. "2D WendlandC2 artificial Fourtakas single", followed by " CSPM" and " SPS" when
  // those are on.
  std::string combinationName() const;
};

// Dictionary words <-> enums; an unknown word is a FatalError listing the valid ones.
const char* toName(KernelType);
const char* toName(ViscosityType);
const char* toName(DensityDiffusionType);
const char* toName(BoundaryType);
const char* toName(KernelCorrectionType);
const char* toName(TurbulenceType);
const char* toName(IntegratorType);
const char* toName(PairPrecision);
const char* toName(ShiftingType);
KernelType kernelFromName(const std::string&);
ViscosityType viscosityFromName(const std::string&);
DensityDiffusionType densityDiffusionFromName(const std::string&);
BoundaryType boundaryFromName(const std::string&);
IntegratorType integratorFromName(const std::string&);
PairPrecision precisionFromName(const std::string&);

}  // namespace sph
