// surfacePressureForces: the pressure integrated over a cylinder's face (paper §6), against
// closed forms: buoyancy of a submerged disc, and the potential-flow load of an accelerating
// stream past a cylinder (Ca = 1) under a free surface.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../core/TempCase.hpp"
#include "LatticeBlock.hpp"
#include "core/Error.hpp"
#include "functionObjects/surfacePressureForces/SurfacePressureForces.hpp"

using namespace sph;
using sph::test::addBlock;
using sph::test::context;
using sph::test::TempCase;

namespace {
constexpr double rho0 = 1000, g = 9.81, pi = std::numbers::pi;

Dictionary objectDict(const std::string& surface, const std::string& extra = "") {
  std::string text = "type surfacePressureForces; surface { ";
  text.append(surface).append(" } ").append(extra);
  return Dictionary::parse(text);
}
}  // namespace

// A disc of radius a held under the surface in still water (2D, per metre): F_z = rho g pi a^2
// and no F_x. With the hydrostatic part carried to each point (Eq. 15) every neighbour gives the
// point's own pressure, so the sum is exact to round-off; without the carry the half support's
// offset (about 0.42 h outward) would err by about 0.42 h / a = 6 % here (an estimate).
TEST(SurfacePressureForces, BuoyancyOfASubmergedDisc2D) {
  TempCase tc;
  const double dx = 0.01, a = 0.1, level = 1.0;
  ParticleStore ps;
  addBlock(ps, {0, 0, 0}, {1, 0, level}, dx, 2,
           [&](double x, double, double z) { return std::hypot(x - 0.5, z - 0.5) > a; });
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = real(rho0 * g * (level - ps.z[i]));
  SurfacePressureForces f("disc",
                          objectDict("type cylinder; point1 (0.5 0 0.5); point2 (0.5 1 0.5); radius 0.1;"),
                          context(tc, 2, 1.5 * dx));
  f.compute(ps);
  const double exact = rho0 * g * pi * a * a;
  EXPECT_NEAR(f.force().z(), exact, 1e-9 * exact);
  EXPECT_NEAR(f.force().x(), 0.0, 1e-9 * exact);
}

// Potential flow round a cylinder of radius a in a stream accelerating at A along x, damped
// linearly to the surface as a wave's pressure is: p = rho g (d - z) + c (r + a^2/r) cos(theta)
// (d - z)/d with c = -rho A, whose normal gradient vanishes on the face. Its load:
// F_x = -c 2 pi a^2 d/2 and M_y about the bed -c 2 pi a^2 d^2/6 (Ca = 1).
struct PotentialFlowCylinder {
  static constexpr double dx = 0.02, a = 0.15, d = 0.5, c = -rho0 * 2.0;  // A = 2 m/s^2
  static constexpr double Fx = -c * 2 * pi * a * a * d / 2, My = -c * 2 * pi * a * a * d * d / 6;
  TempCase tc;
  ParticleStore ps;
  PotentialFlowCylinder() {
    addBlock(ps, {0, 0, 0}, {1, 1, d}, dx, 3,
             [&](double x, double y, double) { return std::hypot(x - 0.5, y - 0.5) > a; });
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double rx = ps.x[i] - 0.5, ry = ps.y[i] - 0.5, r = std::hypot(rx, ry), z = ps.z[i];
      ps.p[i] = real(rho0 * g * (d - z) + c * (r + a * a / r) * (rx / r) * (d - z) / d);
    }
  }
  SurfacePressureForces loads(const std::string& extra) const {
    SurfacePressureForces f(
        "cylinder",
        objectDict("type cylinder; point1 (0.5 0.5 0); point2 (0.5 0.5 0.8); radius 0.15;",
                   "CofR (0.5 0.5 0); " + extra),
        context(tc, 3, 1.5 * dx));
    f.compute(ps);
    return f;
  }
};

// Read at the face; the rings of points above the surface read air. Measured -0.06 % (force)
// and +0.34 % (moment); tolerance 1 %.
TEST(SurfacePressureForces, PotentialFlowLoadOnACylinderUnderASurface3D) {
  using P = PotentialFlowCylinder;
  const P flow;
  const SurfacePressureForces f = flow.loads("");
  EXPECT_NEAR(f.force().x(), P::Fx, 0.01 * P::Fx);
  EXPECT_NEAR(f.moment().y(), P::My, 0.01 * P::My);
  EXPECT_NEAR(f.force().y(), 0.0, 0.005 * P::Fx);
  for (std::size_t k = 0; k < f.samples().points.size(); ++k) {  // above z = d + 2h: air
    if (f.samples().points[k].z() > P::d + 3 * P::dx) {
      ASSERT_EQ(f.pressure(k), 0.0) << "point " << k;
    }
  }
}

// The same flow read one particle out (offset dx): the potential's pressure there is
// (a + delta + a^2/(a + delta)) / (2a) = 1.008 of the face's, the hydrostatic part still exact.
// Measured +0.87 % (force) and +1.27 % (moment); tolerance 2 %.
TEST(SurfacePressureForces, OffsetReadsTheDynamicPartOutInTheFluid3D) {
  using P = PotentialFlowCylinder;
  const SurfacePressureForces f = P().loads("offset 0.02;");
  EXPECT_NEAR(f.force().x(), P::Fx, 0.02 * P::Fx);
  EXPECT_NEAR(f.moment().y(), P::My, 0.02 * P::My);
}

TEST(SurfacePressureForces, OffsetBeyondTheSupportIsRefused) {
  TempCase tc;
  EXPECT_THROW(
      SurfacePressureForces(
          "s", objectDict("type cylinder; point1 (0 0 0); point2 (0 0 1); radius 0.1;", "offset 0.06;"),
          context(tc, 3, 0.03)),
      FatalIOError);
}

TEST(SurfacePressureForces, UnknownSurfaceTypeListsTheValidOnes) {
  TempCase tc;
  try {
    SurfacePressureForces f("s", objectDict("type sphere; radius 0.1;"), context(tc, 3, 0.03));
    FAIL() << "expected an error";
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("valid: cylinder"), std::string::npos) << e.what();
  }
}

TEST(SurfacePressureForces, TwoDimensionalAxisMustBeAlongY) {
  TempCase tc;
  EXPECT_THROW(
      SurfacePressureForces("s", objectDict("type cylinder; point1 (0 0 0); point2 (0 0 1); radius 0.1;"),
                            context(tc, 2, 0.03)),
      FatalIOError);
}
