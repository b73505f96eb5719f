// Issue 4: the fill rule (fluid below a level inside the tank, minus structures) with its
// hydrostatic density, wave-maker paddles split into plates, beaches (walls with their layers
// inside the shape), and primitives as walls in 2D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "GeometryTestUtils.hpp"
#include "core/Error.hpp"

using namespace sph;
using namespace sph::test;

namespace {
// A pile through the bed of a tank, water below a level (the fill rule and the wall vectors).
const char* const pileInTank =
    "dimension 3; dx 0.02; geometry {"
    " pile { type cylinder; role structure; point1 (0.5 0.3 -0.1); point2 (0.5 0.3 0.6); radius 0.1; }"
    " tank { type box; role wall; min (0 0 0); max (1 0.6 0.5); open (zMax); }"
    " water { type box; role fluid; min (0 0 0); max (1 0.6 0.5); level 0.34; } }";
}  // namespace

TEST(CaseFeatures, FluidBelowLevelMinusStructuresWithHydrostaticDensity) {
  auto r = buildFrom(pileInTank);
  const ParticleStore& ps = r.particles;
  const double B = r.c0 * r.c0 * 1000 / 7;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != 0) continue;
    ++fluid;
    ASSERT_LT(ps.z[i], 0.34);
    ASSERT_GT(std::hypot(ps.x[i] - 0.5, ps.y[i] - 0.3), 0.1) << "fluid inside the structure";
    // Tait-consistent with the level: p = rho0 g (level - z) (formulas.md (e)).
    ASSERT_NEAR(B * (std::pow(ps.rho[i] / 1000, 7) - 1), 1000 * 9.81 * (0.34 - ps.z[i]),
                1e-6 * 1000 * 9.81 * 0.34);
  }
  // Volume below the level minus the pile, within 2 % (fluid closer than 0.75 dx to the
  // pile's layers is dropped: about dx/2 around it).
  const double V = 1 * 0.6 * 0.34 - std::numbers::pi * 0.01 * 0.34;
  std::printf("  fluid volume / (tank below level - pile) = %.4f\n", fluid * 8e-6 / V);
  EXPECT_NEAR(fluid * 8e-6 / V, 1.0, 0.02);
  EXPECT_GT(r.groups[0].count, 1000u);
  EXPECT_EQ(r.groups[0].role, "structure");
}

TEST(CaseFeatures, PaddleIsSplitIntoPlatesFiveDxWide) {
  auto r = buildFrom(
      "dimension 3; dx 0.02; geometry {"
      " tank { type box; role wall; min (0 0 0); max (2 1 0.6); open (xMin zMax); }"
      " paddle { type box; role paddle; min (-0.04 0 0); max (0 1 0.6); }"
      " water { type box; role fluid; min (0 0 0); max (2 1 0.6); level 0.4; } }");
  const ParticleStore& ps = r.particles;
  ASSERT_EQ(r.groups.size(), 12u);  // tank, 10 plates, water
  std::map<int, std::pair<double, double>> span;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != static_cast<std::uint8_t>(ParticleType::paddle)) continue;
    const int plate = ps.group[i] - 1;
    ASSERT_GE(plate, 0);
    ASSERT_LT(plate, 10);
    ASSERT_EQ(ps.groupNames[ps.group[i]], "paddle_" + std::to_string(plate));
    auto [it, fresh] = span.try_emplace(plate, ps.y[i], ps.y[i]);
    it->second.first = std::min(it->second.first, ps.y[i]),
    it->second.second = std::max(it->second.second, ps.y[i]);
  }
  ASSERT_EQ(span.size(), 10u);
  for (const auto& [k, s] : span) {  // each plate within its 0.1 m band of y
    EXPECT_GE(s.first, 0.1 * k);
    EXPECT_LE(s.second, 0.1 * (k + 1));
    EXPECT_EQ(r.groups[static_cast<std::size_t>(k + 1)].count, 5u * 2 * 30)
        << k;  // 5 in y × 2 layers × 30 in z
  }
  auto w = buildFrom(
      "dimension 3; dx 0.02; geometry { paddle { type box; role paddle; min (-0.04 0 0); max (0 1 0.6); "
      "plateWidth 0.25; }"
      " water { type box; role fluid; min (0 0 0); max (2 1 0.6); level 0.4; } }");
  EXPECT_EQ(w.groups.size(), 5u);
}

TEST(CaseFeatures, SlopingBeachIsAWallWithLayersBelowThePlane) {
  // 2D: a 1:5 beach from x = 1 (z = 0) up, in a tank; fluid below z = 0.3.
  auto r = buildFrom(
      "dimension 2; dx 0.01; geometry {"
      " tank  { type box; role wall; min (0 0 0); max (3 0 0.6); open (zMax); }"
      " beach { type halfSpace; role wall; wallSide inside; point (1 0 0); normal (-0.2 0 1);"
      " min (1 0 0); max (3 0 0.6); }"
      " water { type box; role fluid; min (0 0 0); max (3 0 0.6); level 0.3; } }");
  const ParticleStore& ps = r.particles;
  const Vec3 n = Vec3(-0.2, 0, 1).normalized();
  std::size_t beach = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3 p(ps.x[i], ps.y[i], ps.z[i]);
    const double s = (p - Vec3(1, 0, 0)).dot(n);  // height above the beach plane
    if (ps.group[i] == 1) {
      ++beach;
      EXPECT_EQ(ps.type[i], static_cast<std::uint8_t>(ParticleType::wall));
      const double k = (-s / 0.01 - 0.5);  // layers at dx/2 and 3dx/2 below the plane
      EXPECT_NEAR(k, std::round(k), 1e-6);
    }
    if (ps.type[i] == 0 && p.x() > 1) {
      EXPECT_GT(s, 0.0) << "fluid under the beach at " << p.transpose();
    }
  }
  EXPECT_NEAR(beach, 2 * 2.0 * std::sqrt(1 + 0.04) / 0.01, 20);  // two layers along the 2.04 m slope
  EXPECT_GE(minDistance(positions(ps, true), positions(ps, false), 0.02), 0.5 * 0.01);
}

TEST(CaseFeatures, PolygonTankIn2D) {
  // A trapezoidal tank (sloping right side) as a wall, filled to 0.2 m.
  auto r = buildFrom(
      "dimension 2; dx 0.01; geometry {"
      " tank  { type polygon; role wall; points ((0 0 0) (1 0 0) (1.4 0 0.4) (0 0 0.4)); }"
      " water { type polygon; role fluid; points ((0 0 0) (1 0 0) (1.4 0 0.4) (0 0 0.4)); level 0.2; } }");
  const auto fluid = positions(r.particles, true), wall = positions(r.particles, false);
  EXPECT_GE(minDistance(fluid, wall, 0.02), 0.5 * 0.01);
  const double area = 0.2 * (1 + 1.2) / 2;  // the trapezoid below z = 0.2
  EXPECT_NEAR(fluid.size() * 1e-4 / area, 1.0, 0.05);
}

TEST(CaseFeatures, CutRemovesASphereFromTheWater) {
  // 3D: a box of water minus a sphere of radius 0.1 (dx = R/20): the volume removed within 1 %.
  auto whole = buildFrom(
      "dimension 3; dx 0.005; geometry { water { type box; role fluid; min (0 0 0); max (0.3 0.3 0.3); } }");
  auto cut = buildFrom(
      "dimension 3; dx 0.005; geometry { water { type box; role fluid; min (0 0 0); max (0.3 0.3 0.3); }"
      " hole { type sphere; role cut; centre (0.15 0.15 0.15); radius 0.1; } }");
  const double removed = (whole.particles.size() - cut.particles.size()) * std::pow(0.005, 3);
  EXPECT_NEAR(removed / (4.0 / 3 * std::numbers::pi * 1e-3), 1.0, 0.01);
}

TEST(CaseFeatures, PaddleIn2DIsOnePlate) {
  auto r = buildFrom(
      "dimension 2; dx 0.01; geometry { paddle { type box; role paddle; min (-0.02 0 0); max (0 0 0.5); }"
      " water { type box; role fluid; min (0 0 0); max (1 0 0.5); level 0.3; } }");
  ASSERT_EQ(r.particles.groupNames, (std::vector<std::string>{"paddle", "water"}));
  EXPECT_EQ(r.groups[0].count, 2u * 50);
  EXPECT_EQ(r.particles.type[0], static_cast<std::uint8_t>(ParticleType::paddle));
}

TEST(CaseFeatures, SurfaceIn2DIsItsSectionByTheYZeroPlane) {
  // A box STL spanning y in [-0.5, 0.5]: in 2D its section is the rectangle 0.4 m x 0.2 m.
  const auto dir = caseFolder("surface2D");
  writeStlAscii(dir / "constant/geometry/block.stl", cube({0.1f, -0.5f, 0.1f}, {0.5f, 0.5f, 0.3f}));
  auto r = buildFrom("dimension 2; dx 0.01; geometry { b { type surface; role fluid; file \"block.stl\"; } }",
                     dir);
  EXPECT_EQ(r.particles.count(ParticleType::fluid), 40u * 20u);
  for (std::size_t i = 0; i < r.particles.size(); ++i) ASSERT_EQ(r.particles.y[i], 0.0);
}

// Ghost-node walls (docs/boundaries.md): every boundary particle's toWall vector reaches its
// wall's surface (|v| = its distance to the surface), its mirror p + 2 v lies in the water's
// space (inside the tank, outside the pile), and a tank's corner column points at the corner.
// Particles whose mirrors would leave that space (the pile's below the bed and above the tank's
// top, the bed's under the pile) carry none.
TEST(CaseFeatures, WallVectorsReachTheSurfaceAndMirrorIntoTheWater) {
  auto r = buildFrom(pileInTank);
  const ParticleStore& ps = r.particles;
  ASSERT_TRUE(ps.hasField("toWallX") && ps.hasField("toWallY") && ps.hasField("toWallZ"));
  const auto& wx = ps.field("toWallX");
  const auto& wy = ps.field("toWallY");
  const auto& wz = ps.field("toWallZ");
  std::size_t tank = 0, pile = 0, none = 0, corners = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3 p(ps.x[i], ps.y[i], ps.z[i]), v(wx[i], wy[i], wz[i]);
    if (ps.type[i] == 0) {
      ASSERT_EQ(v.norm(), 0.0) << "fluid carries no wall vector";
      continue;
    }
    if (v.norm() == 0) {
      ++none;
      const bool pileOutside = ps.group[i] == 0 && (p.z() < 0.01 || p.z() > 0.49);
      const bool bedUnderPile = ps.group[i] == 1 && std::hypot(p.x() - 0.5, p.y() - 0.3) < 0.1 + 0.02;
      EXPECT_TRUE(pileOutside || bedUnderPile) << "only the pile's particles below the bed or above the "
                                                  "tank, and the bed's under the pile, lack a mirror";
      continue;
    }
    const Vec3 g = p + 2 * v;
    const double e = 1e-9;  // a layer staggered onto a face's edge mirrors onto the next face
    EXPECT_TRUE(g.x() > -e && g.x() < 1 + e && g.y() > -e && g.y() < 0.6 + e && g.z() > -e)
        << "mirror outside the tank";
    EXPECT_GT(std::hypot(g.x() - 0.5, g.y() - 0.3), 0.1 - 1e-6) << "mirror inside the pile";
    if (ps.group[i] == 0) {  // the pile: to its lateral surface
      ++pile;
      EXPECT_NEAR(std::hypot(p.x() - 0.5, p.y() - 0.3) + v.norm(), 0.1, 1e-5);
    } else {  // the tank: to the nearest point of the box
      ++tank;
      const Vec3 c(std::clamp(p.x(), 0.0, 1.0), std::clamp(p.y(), 0.0, 0.6), std::clamp(p.z(), 0.0, 0.5));
      EXPECT_NEAR((p + v - c).norm(), 0, 1e-6);
      corners += (p.x() < 0 && p.y() < 0 && p.z() < 0);
      if (p.x() < 0 && p.y() < 0 && p.z() < 0) {
        EXPECT_GT(v.x(), 0);
        EXPECT_GT(v.y(), 0);
        EXPECT_GT(v.z(), 0);
      }
    }
  }
  std::printf("  wall vectors: tank %zu, pile %zu, none %zu, tank corner-column particles %zu\n", tank, pile,
              none, corners);
  EXPECT_GT(tank, 5000u);
  EXPECT_GT(pile, 500u);
  EXPECT_GT(corners, 0u);
  EXPECT_LT(none, 800u);
}

TEST(CaseFeatures, FluidLayersFollowACurvedBody) {
  // `fluidLayers 3;` on the pile: the fluid within 3 dx of its face lies on the offset surfaces
  // (k + 1/2) dx out, the rest on the lattice; the water keeps its volume, level and group.
  // Without it the nearest fluid lies anywhere from 0.75 to 1.5 dx from the pile's outer layer.
  std::string setup = pileInTank;
  setup.replace(setup.find("radius 0.1; }"), 13, "radius 0.1; fluidLayers 3; }");
  auto r = buildFrom(setup);
  const ParticleStore& ps = r.particles;
  ASSERT_EQ(r.fluidLayered.size(), 1u);
  EXPECT_EQ(r.fluidLayered[0].entry, "pile");
  EXPECT_GT(r.fluidLayered[0].particles, 2000u);  // about 3 x 2 pi 0.13 / 0.02 x 17 rows = 2 100
  const double dx = 0.02;
  std::size_t fluid = 0, offLayer = 0;
  double volume = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != 0) continue;
    ++fluid;
    volume += ps.mass[i] / 1000;
    ASSERT_LT(ps.z[i], 0.34);
    ASSERT_EQ(r.groups[ps.group[i]].name, "water");
    const double phi = std::hypot(ps.x[i] - 0.5, ps.y[i] - 0.3) - 0.1;  // the face's distance
    if (phi < 3 * dx) {
      const double k = phi / dx - 0.5;
      if (std::abs(k - std::round(k)) > 1e-6) ++offLayer;
    }
  }
  EXPECT_EQ(offLayer, 0u) << "fluid within 3 dx of the pile off its offset surfaces";
  const double V = 1 * 0.6 * 0.34 - std::numbers::pi * 0.01 * 0.34;
  std::printf("  fluid volume / (tank below level - pile) = %.4f, %zu fluid\n", volume / V, fluid);
  EXPECT_NEAR(volume / V, 1.0, 0.02);
}

TEST(CaseFeatures, RelaxFluidEvensTheKernelSumBesideACurvedBody) {
  // `relaxFluid { band 0.1; }` on the pile: the fluid within 0.1 m of its face, mirrored in the
  // level, moves until sum_j V_j grad W_ij nearly vanishes; the top 2h moves too but none rises
  // above the top layer (z = 0.33), enters the pile or comes nearer a boundary particle than
  // minWallDistance (0.75 dx); none is lost, and each keeps its group.
  std::string setup = pileInTank;
  setup.replace(setup.find("radius 0.1; }"), 13, "radius 0.1; relaxFluid { band 0.1; iterations 200; } }");
  const auto lattice = buildFrom(pileInTank);
  const auto r = buildFrom(setup);
  ASSERT_TRUE(r.relaxation.has_value());
  EXPECT_FALSE(lattice.relaxation.has_value());
  std::printf("  %zu relaxed: mean h|grad C| %.5f -> %.5f, largest displacement %.2f dx\n",
              r.relaxation->moved, r.relaxation->before, r.relaxation->after,
              r.relaxation->largestDisplacement);
  EXPECT_GT(r.relaxation->moved, 1000u);  // about 2 pi 0.15 0.1 x 0.2 / 0.02^3 = 2 400
  EXPECT_LT(r.relaxation->after, 0.2 * r.relaxation->before);
  const ParticleStore& ps = r.particles;
  ASSERT_EQ(ps.size(), lattice.particles.size());
  EXPECT_EQ(ps.count(ParticleType::fluid), lattice.particles.count(ParticleType::fluid));
  const double dx = 0.02, B = r.c0 * r.c0 * 1000 / 7;
  std::vector<std::size_t> wall;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] != 0 && std::hypot(ps.x[i] - 0.5, ps.y[i] - 0.3) < 0.3) wall.push_back(i);
  std::size_t moved = 0, movedTop = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != 0) continue;
    const double dr =
        std::hypot(std::hypot(ps.x[i] - lattice.particles.x[i], ps.y[i] - lattice.particles.y[i]),
                   ps.z[i] - lattice.particles.z[i]);
    if (dr < 1e-12) continue;
    ++moved;
    if (ps.z[i] > 0.34 - 3 * dx) ++movedTop;
    ASSERT_EQ(r.groups[ps.group[i]].name, "water");
    ASSERT_LE(ps.z[i], 0.33 + 1e-12);
    ASSERT_GT(std::hypot(ps.x[i] - 0.5, ps.y[i] - 0.3), 0.1) << "fluid inside the pile";
    for (std::size_t w : wall)
      ASSERT_GE(std::hypot(std::hypot(ps.x[i] - ps.x[w], ps.y[i] - ps.y[w]), ps.z[i] - ps.z[w]),
                0.75 * dx * (1 - 1e-9))
          << "fluid " << i << " moved nearer than 0.75 dx to a boundary particle";
    // The density is hydrostatic at the new height (formulas.md (e)).
    ASSERT_NEAR(B * (std::pow(ps.rho[i] / 1000, 7) - 1), 1000 * 9.81 * (0.34 - ps.z[i]),
                1e-6 * 1000 * 9.81 * 0.34);
  }
  EXPECT_EQ(moved, r.relaxation->moved);
  std::printf("  %zu of them in the top 2h\n", movedTop);
  EXPECT_GT(movedTop, 500u);  // about 2 pi 0.15 0.1 x 0.06 / 0.02^3 = 700

  // Bad input names the key.
  const auto keyOf = [](const std::string& s) {
    try {
      buildFrom(s);
    } catch (const FatalIOError& e) {
      return std::string(e.key()) + ": " + e.what();
    }
    return std::string("no error");
  };
  std::string onFluid = pileInTank;
  onFluid.replace(onFluid.find("level 0.34; }"), 13, "level 0.34; relaxFluid { } }");
  EXPECT_EQ(keyOf(onFluid).rfind("relaxFluid:", 0), 0u) << keyOf(onFluid);
  std::string badBand = pileInTank;
  badBand.replace(badBand.find("radius 0.1; }"), 13, "radius 0.1; relaxFluid { band -1; } }");
  EXPECT_EQ(keyOf(badBand).rfind("band:", 0), 0u) << keyOf(badBand);
  std::string notDict = pileInTank;
  notDict.replace(notDict.find("radius 0.1; }"), 13, "radius 0.1; relaxFluid 0.1; }");
  EXPECT_NE(keyOf(notDict).find("expected a dictionary"), std::string::npos) << keyOf(notDict);
}
