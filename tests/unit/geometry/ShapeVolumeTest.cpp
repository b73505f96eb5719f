// Issue 4, must show "volume": fluid filling a sphere, a cylinder and an STL torus; particle
// count × dx^dim equals the analytic volume within 1 % at dx <= R/20 (R: the smallest radius).
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "GeometryTestUtils.hpp"

using namespace sph;
using namespace sph::test;
using std::numbers::pi;

namespace {
double fluidVolume(const CaseBuildResult& r, double dx, int dim) {
  const double v = r.particles.count(ParticleType::fluid) * std::pow(dx, dim);
  std::printf("  %zu fluid particles, count x dx^%d = %.6g\n", r.particles.count(ParticleType::fluid), dim,
              v);
  return v;
}
}  // namespace

TEST(ShapeVolume, SphereWithin1Percent) {
  const double R = 0.2, dx = R / 20;
  auto r = buildFrom(
      "dimension 3; dx 0.01; geometry { s { type sphere; role fluid; centre (0.013 -0.021 0.5); radius 0.2; "
      "} }");
  const double V = 4.0 / 3 * pi * R * R * R;
  EXPECT_NEAR(fluidVolume(r, dx, 3) / V, 1.0, 0.01) << r.particles.size() << " particles";
}

TEST(ShapeVolume, TiltedCylinderWithin1Percent) {
  // Axis along (1 2 3)/|.|, length 0.6, radius 0.15, dx = R/20.
  const double R = 0.15, dx = R / 20, L = 0.6;
  const Vec3 a = Vec3(1, 2, 3).normalized() * L;
  const std::string setup = "dimension 3; dx " + std::to_string(dx) +
                            "; geometry { c { type cylinder; role fluid; point1 (0.1 0.2 0.3); point2 (" +
                            std::to_string(0.1 + a.x()) + " " + std::to_string(0.2 + a.y()) + " " +
                            std::to_string(0.3 + a.z()) + "); radius 0.15; } }";
  auto r = buildFrom(setup);
  EXPECT_NEAR(fluidVolume(r, dx, 3) / (pi * R * R * L), 1.0, 0.01);
}

TEST(ShapeVolume, StlTorusWithin1Percent) {
  // A non-convex surface: torus R = 0.5, tube r = 0.2, dx = r/20 (ascii STL, 240 × 120 facets).
  const auto dir = caseFolder("torusVolume");
  writeStlAscii(dir / "constant/geometry/torus.stl", torus(0.5, 0.2, 240, 120, {0.003, -0.007, 0.4}));
  auto r = buildFrom("dimension 3; dx 0.01; geometry { t { type surface; role fluid; file \"torus.stl\"; } }",
                     dir);
  const double V = 2 * pi * pi * 0.5 * 0.2 * 0.2;
  EXPECT_NEAR(fluidVolume(r, 0.01, 3) / V, 1.0, 0.01) << r.particles.size() << " particles";
  // No particle outside the torus: distance to the tube's axis circle below r.
  for (const auto& p : positions(r.particles, true)) {
    const double rho = std::hypot(p.x() - 0.003, p.y() + 0.007);
    ASSERT_LT(std::hypot(rho - 0.5, p.z() - 0.4), 0.2 + 1e-3) << p.transpose();
  }
}

TEST(ShapeVolume, CircleAndPolygon2DWithin1Percent) {
  const double dx = 0.01;  // circle R = 0.2 (R/20), a trapezoid with a sloping side
  auto c = buildFrom(
      "dimension 2; dx 0.01; geometry { s { type sphere; role fluid; centre (0.5 0 0.5); radius 0.2; } }");
  EXPECT_NEAR(fluidVolume(c, dx, 2) / (pi * 0.04), 1.0, 0.01);
  auto p = buildFrom(
      "dimension 2; dx 0.01; geometry { p { type polygon; role fluid; points ((0 0 0) (1 0 0) (0.7 0 0.3) (0 "
      "0 0.3)); } }");
  EXPECT_NEAR(fluidVolume(p, dx, 2) / (0.3 * (1 + 0.7) / 2), 1.0, 0.01);
}

TEST(ShapeVolume, HalfSpaceBelowASlopeInABox) {
  // Fluid below the plane z = 0.1 + 0.2 x within [0, 1] × [0, 0.5] (2D): a trapezoid of area 0.2.
  auto r = buildFrom(
      "dimension 2; dx 0.01; geometry { h { type halfSpace; role fluid; point (0 0 0.1); normal (-0.2 0 1);"
      " min (0 0 0); max (1 0 0.5); } }");
  EXPECT_NEAR(fluidVolume(r, 0.01, 2) / 0.2, 1.0, 0.01);
}

TEST(ShapeVolume, PolygonExtrudedIn3DWithin1Percent) {
  // A breakwater section (trapezoid, 0.3 m high) extruded over y in [0, 0.4].
  auto r = buildFrom(
      "dimension 3; dx 0.01; geometry { p { type polygon; role fluid; points ((0 0 0) (0.8 0 0) (0.5 0 0.3) "
      "(0.3 0 0.3));"
      " yRange (0 0.4); } }");
  EXPECT_NEAR(fluidVolume(r, 0.01, 3) / (0.3 * (0.8 + 0.2) / 2 * 0.4), 1.0, 0.01);
}
