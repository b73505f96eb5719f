// Lattice and setupCase tests: counts, mass, wall layers, spacing, ids (issue: foundation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "geometry/CaseBuilder.hpp"
#include "geometry/Hydrostatics.hpp"
#include "geometry/Lattice.hpp"

using namespace sph;

namespace {
double minDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 1e300;
  for (const auto& p : a)
    for (const auto& q : b) d = std::min(d, (p - q).norm());
  return d;
}

const char* damBreakSetup = R"(
dimension 2;
dx 0.05;
depth 0.6;
wallLayout { layers 2; layerSpacing 0.5; stagger yes; }
geometry
{
    tank   { type box; role wall;  min (0 0 0); max (1.6 0 1); open (zMax); }
    column { type box; role fluid; min (0 0 0); max (0.4 0 $depth); }
}
)";
const char* sphProps = "coefSound 10; hCoef 1.5;";
const char* physProps = "rho0 1000; nu 1e-6; g (0 0 -9.81);";

CaseBuildResult build(const std::string& setup) {
  return buildCase(Dictionary::parse(setup, "setupDict"), Dictionary::parse(sphProps, "sphProperties"),
                   PhysicalProperties::read(Dictionary::parse(physProps, "physicalProperties")));
}
}  // namespace

TEST(Lattice, FluidBoxCountAndMassMatchVolume2D) {
  const double dx = 0.01;
  auto pts = fillBoxLattice({0, 0, 0}, {1, 0, 2}, dx, 2).points;
  EXPECT_EQ(pts.size(), 100u * 200u);
  const double mass = 1000 * dx * dx * pts.size();
  EXPECT_NEAR(mass, 1000 * 1.0 * 2.0, 1000 * dx * dx);
  for (const auto& p : pts) {
    EXPECT_GE(p.x(), dx / 2 - 1e-12);
    EXPECT_LE(p.z(), 2 - dx / 2 + 1e-12);
  }
}

// A side that is not a whole number of dx: the lattice is fitted to the box (half a spacing
// inside every face) and its cells hold the box's volume exactly.
TEST(Lattice, FluidBoxFittedToANonMultipleBox3D) {
  const double dx = 0.03;  // 0.5/0.03 = 16.7, 0.4/0.03 = 13.3, 0.3/0.03 = 10
  const Vec3 lo{0, 0, 0}, hi{0.5, 0.4, 0.3};
  auto pts = fitBoxLattice(lo, hi, dx, 3, std::numeric_limits<int>::max());
  ASSERT_EQ(pts.size(), 17u * 13u * 10u);
  const FittedPoints cut = fillBoxLattice(lo, hi, dx, 3);
  ASSERT_EQ(cut.points.size(), pts.size());
  double v = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_TRUE(cut.points[i] == pts[i]);  // a solid box's fit with every layer kept
    v += cut.volume[i] * dx * dx * dx;
  }
  EXPECT_NEAR(v, 0.5 * 0.4 * 0.3, 1e-12);
  Vec3 mn = pts[0], mx = pts[0];
  for (const auto& p : pts)
    for (int a = 0; a < 3; ++a) mn[a] = std::min(mn[a], p[a]), mx[a] = std::max(mx[a], p[a]);
  const double step[3] = {0.5 / 17, 0.4 / 13, 0.03};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(mn[a], step[a] / 2, 1e-12) << "axis " << a;
    EXPECT_NEAR(hi[a] - mx[a], step[a] / 2, 1e-12) << "axis " << a;
  }
  for (double f : fillBoxLattice(lo, {0.51, 0.39, 0.3}, dx, 3).volume)  // whole numbers of dx
    EXPECT_NEAR(f, 1.0, 1e-12);
}

// Cut at planes inside it, each piece of the box is fitted on its own: half a piece's spacing
// from each plane, the cells summing to the box's volume; a piece under dx/2 holds no points
// and planes outside the box change nothing.
TEST(Lattice, FluidBoxCutAtPlanesInsideIt2D) {
  const double dx = 0.1;
  const Vec3 lo{0, 0, 0}, hi{1, 0, 0.5};
  const FittedPoints f = fillBoxLattice(lo, hi, dx, 2, {{{0.33, 0.36, 1.7, -2}, {0.5}, {0.2}}});
  // x pieces 0.33 (3 points 0.11 apart), 0.03 (none), 0.64 (6, 0.64/6); z 0.2 (2) and 0.3 (3);
  // 2D ignores y
  std::vector<double> xs, zs;
  double v = 0;
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    xs.push_back(f.points[i].x()), zs.push_back(f.points[i].z());
    EXPECT_EQ(f.points[i].y(), 0.0);
    v += f.volume[i] * dx * dx;
  }
  std::sort(xs.begin(), xs.end()), xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(zs.begin(), zs.end()), zs.erase(std::unique(zs.begin(), zs.end()), zs.end());
  ASSERT_EQ(xs.size(), 9u);
  EXPECT_NEAR(xs[0], 0.055, 1e-12);
  EXPECT_NEAR(xs[2], 0.33 - 0.055, 1e-12);
  EXPECT_NEAR(xs[3], 0.36 + 0.64 / 12, 1e-12);  // the 0.03 piece between the planes holds none
  EXPECT_NEAR(xs[8], 1 - 0.64 / 12, 1e-12);
  ASSERT_EQ(zs.size(), 5u);
  EXPECT_NEAR(zs[1], 0.15, 1e-12);
  EXPECT_NEAR(zs[2], 0.25, 1e-12);
  EXPECT_NEAR(v, 1.0 * 0.5 - 0.03 * 0.5, 1e-12);
}

// The breakwater basin's miniature (0.585 m wide at dx 0.03125: 18.72 dx): the fluid stands
// dx from both side walls, not 0.72 dx from one, and its mass is the box's volume times rho0;
// a level below the box's top is where the fitted lattice ends.
TEST(CaseBuilder, FluidBoxAgainstWallsOfANonMultipleWidth) {
  const std::string setup = R"(
dimension 3; dx 0.03125;
geometry
{
    basin { type box; role wall;  min (0 0 0); max (0.5 0.585 0.5); open (zMax); }
    water { type box; role fluid; min (0 0 0); max (0.5 0.585 0.4); level 0.25; }
}
)";
  CaseBuildResult r = build(setup);
  const ParticleStore& ps = r.particles;
  double mass = 0, yMax = -1, zMax = -1, wallY = 1e9;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] == 0) {
      mass += ps.mass[i];
      yMax = std::max(yMax, ps.y[i]);
      zMax = std::max(zMax, ps.z[i]);
    } else if (ps.y[i] > 0.585 && ps.x[i] > 0.1 && ps.x[i] < 0.4 && ps.z[i] > 0.05) {  // the side wall
      wallY = std::min(wallY, ps.y[i]);
    }
  }
  EXPECT_NEAR(mass, 1000 * 0.5 * 0.585 * 0.25, 1e-6 * mass);
  EXPECT_NEAR(wallY - yMax, 0.03125 / 2 + 0.585 / 19 / 2, 1e-12);  // about dx (was 0.72 dx)
  EXPECT_NEAR(zMax, 0.25 - 0.03125 / 2, 1e-12);
}

// The breakwater's miniature: a solid box inside the fluid box at faces that are not whole
// numbers of dx from the basin's. The fluid is fitted to its faces too, so it stands half a
// fluid spacing plus half a body spacing from the body's outer particles (0.86-1.46 dx fitted
// to the basin alone), and its mass is rho0 times the water's volume.
TEST(CaseBuilder, FluidFittedToASolidBoxInsideIt) {
  const std::string setup = R"(
dimension 3; dx 0.03125;
geometry
{
    basin      { type box; role wall;      min (0 0 0);   max (1 0.585 0.5); open (zMax); }
    breakwater { type box; role structure; min (0.5 0 0); max (0.74 0.3 0.5); }
    water      { type box; role fluid;     min (0 0 0);   max (1 0.585 0.25); }
}
)";
  CaseBuildResult r = build(setup);
  const ParticleStore& ps = r.particles;
  double mass = 0, seaward = -1, lee = 9, head = 9, bodyX0 = 9, bodyX1 = -1, bodyY1 = -1;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double x = ps.x[i], y = ps.y[i];
    if (ps.type[i] == static_cast<std::uint8_t>(ParticleType::structure)) {
      bodyX0 = std::min(bodyX0, x), bodyX1 = std::max(bodyX1, x), bodyY1 = std::max(bodyY1, y);
    } else if (ps.type[i] == 0) {
      mass += ps.mass[i];
      if (y < 0.28 && x < 0.5) seaward = std::max(seaward, x);
      if (y < 0.28 && x > 0.74) lee = std::min(lee, x);
      if (x > 0.52 && x < 0.72) head = std::min(head, y);
    }
  }
  EXPECT_NEAR(mass, 1000 * (1 * 0.585 - 0.24 * 0.3) * 0.25, 1e-9 * mass);
  // body spacings 0.24/8 and 0.3/10; fluid pieces 0.5/16, 0.26/8 along x and 0.285/9 along y
  EXPECT_NEAR(bodyX0 - seaward, (0.03 + 0.03125) / 2, 1e-12);
  EXPECT_NEAR(lee - bodyX1, (0.03 + 0.0325) / 2, 1e-12);
  EXPECT_NEAR(head - bodyY1, (0.03 + 0.285 / 9) / 2, 1e-12);
}

TEST(Lattice, WallLayersCountAndSpacing2D) {
  const double dx = 0.1;
  WallLayout w;  // two staggered layers, dx/2 apart
  w.layerSpacing = 0.5;
  w.open[5] = true;
  auto pts = boxWallLattice({0, 0, 0}, {1, 0, 1}, dx, 2, w);
  // Layer 0 at dx/2 outside: bottom 12 points (x = -0.05..1.05), sides 11 each above it.
  // Layer 1 at dx outside, staggered: bottom 13 points (x = -0.1..1.1), sides 11 each above it (z = 0..1).
  std::size_t layer0 = 0, layer1 = 0;
  for (const auto& p : pts) {
    const double dOut = std::max({-p.x(), p.x() - 1, -p.z()});
    if (std::abs(dOut - 0.05) < 1e-9)
      ++layer0;
    else if (std::abs(dOut - 0.1) < 1e-9)
      ++layer1;
    else
      ADD_FAILURE() << "point off the layers at " << p.transpose();
  }
  EXPECT_EQ(layer0, 12u + 2 * 10u);
  EXPECT_EQ(layer1, 13u + 2 * 11u);
  // Neighbouring points of one layer are dx apart; the layers dx/sqrt(2) apart (staggered).
  double dmin = 1e300;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) dmin = std::min(dmin, (pts[i] - pts[j]).norm());
  EXPECT_NEAR(dmin, dx / std::sqrt(2.0), 1e-9);
}

TEST(Lattice, DefaultWallLayersAreDxApartAndStaggered2D) {
  const double dx = 0.1;
  WallLayout w;  // the default: two layers dx apart, the second shifted by dx/2 along the wall
  w.open[5] = true;
  auto pts = boxWallLattice({0, 0, 0}, {1, 0, 1}, dx, 2, w);
  std::size_t layer0 = 0, layer1 = 0;
  for (const auto& p : pts) {
    const double dOut = std::max({-p.x(), p.x() - 1, -p.z()});
    if (std::abs(dOut - 0.05) < 1e-9) {
      ++layer0;
    } else if (std::abs(dOut - 0.15) < 1e-9) {
      ++layer1;
      // Staggered: on the bottom, x = 0, ±0.1, ... (the fluid columns are at 0.05 + k dx).
      if (p.z() < -0.1) {
        EXPECT_NEAR(std::remainder(p.x(), dx), 0.0, 1e-9) << p.transpose();
      }
    } else {
      ADD_FAILURE() << "point off the layers at " << p.transpose();
    }
  }
  EXPECT_EQ(layer0, 12u + 2 * 10u);
  EXPECT_EQ(layer1, 15u + 2 * 11u);  // bottom x = -0.2..1.2 (grown by 1.5 dx), sides z = 0..1
}

TEST(CaseBuilder, BoundaryMassIsDensityTimesTheVolumeEachParticleStandsFor) {
  // Layers dx/2 apart: each boundary particle stands for dx·dx/2 (2D), so m = rho0 dx² / 2.
  const std::string setup = R"(
dimension 2; dx 0.1;
geometry {
  tank  { type box; role wall; min (0 0 0); max (1 0 1); open (zMax); layerSpacing 0.5; }
  water { type box; role fluid; min (0 0 0); max (1 0 0.5); }
}
)";
  CaseBuildResult r = build(setup);
  const ParticleStore& ps = r.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double expected = ps.type[i] == 0 ? 1000 * 0.01 : 1000 * 0.01 * 0.5;
    ASSERT_NEAR(ps.mass[i], expected, 1e-9) << "particle " << ps.id[i];
  }
}

TEST(Lattice, ClosedBox3DHasNoDuplicatesAndCoversCorners) {
  const double dx = 0.1;
  WallLayout w;
  w.layers = 1;
  auto pts = boxWallLattice({0, 0, 0}, {0.5, 0.5, 0.5}, dx, 3, w);
  // A single layer at dx/2 outside: the surface of a 7×7×7 lattice cube = 7³ − 5³ points.
  EXPECT_EQ(pts.size(), 343u - 125u);
  std::set<std::tuple<long, long, long>> keys;
  for (const auto& p : pts)
    keys.insert({std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6)});
  EXPECT_EQ(keys.size(), pts.size());
}

TEST(Lattice, WallLayerOfANonMultipleBoxClosesItsCorners3D) {
  // 0.3 m at dx 0.035 is 8.57 dx: the faces' lattices stopped 0.86 dx short of the far edges,
  // leaving the corner column where two walls meet empty (session 18: fluid went down it and
  // under the bed). Each face now ends on the grown box's edge.
  const double dx = 0.035, d = dx / 2, top = 0.3 + d;
  WallLayout w;
  w.layers = 1;
  auto pts = boxWallLattice({0, 0, 0}, {0.3, 0.3, 0.3}, dx, 3, w);
  int onFarEdge = 0;
  for (const auto& p : pts)
    if (std::abs(p.x() - top) < 1e-9 && std::abs(p.y() - top) < 1e-9) ++onFarEdge;
  EXPECT_GE(onFarEdge, 10);  // the vertical edge x = y = 0.3 + dx/2: 9 lattice levels and its end
  double closest = 1e300;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) closest = std::min(closest, (pts[i] - pts[j]).norm());
  EXPECT_GT(closest, 0.5 * dx);  // the edge's points are no closer than dx/2 to their neighbours
}

TEST(CaseBuilder, DamBreakGroupsIdsAndSpacing) {
  CaseBuildResult r = build(damBreakSetup);
  const ParticleStore& ps = r.particles;
  ASSERT_EQ(ps.groupNames, (std::vector<std::string>{"tank", "column"}));
  EXPECT_EQ(ps.count(ParticleType::fluid), 8u * 12u);
  EXPECT_EQ(r.groups[1].count, 96u);
  std::set<std::uint64_t> ids(ps.id.begin(), ps.id.end());
  EXPECT_EQ(ids.size(), ps.size());
  std::vector<Vec3> fluid, wall;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    (ps.type[i] == 0 ? fluid : wall).emplace_back(ps.x[i], ps.y[i], ps.z[i]);
    EXPECT_EQ(ps.group[i], ps.type[i] == 0 ? 1 : 0);
    // Boundary layers dx/2 apart here: each wall particle stands for half a fluid particle's area.
    EXPECT_DOUBLE_EQ(ps.mass[i], 1000 * 0.05 * 0.05 * (ps.type[i] == 0 ? 1.0 : 0.5));
  }
  EXPECT_GE(minDistance(fluid, wall), 0.05 / 2);
  EXPECT_NEAR(minDistance(fluid, wall), 0.05, 1e-12);
  // Total fluid mass equals rho0 times the column's area, within one particle's worth.
  EXPECT_NEAR(96 * 1000 * 0.05 * 0.05, 1000 * 0.4 * 0.6, 1000 * 0.05 * 0.05);
}

TEST(CaseBuilder, HydrostaticInitialDensityIsTaitConsistent) {
  CaseBuildResult r = build(damBreakSetup);
  const ParticleStore& ps = r.particles;
  EXPECT_NEAR(r.Hmax, 0.6, 1e-12);
  EXPECT_NEAR(r.c0, 10 * std::sqrt(9.81 * 0.6), 1e-9);
  const double B = r.c0 * r.c0 * 1000 / 7;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != 0) continue;
    const double depth = 0.6 - ps.z[i];
    // Tait pressure of the initial density equals rho0 g (depth) (formulas.md (e)).
    EXPECT_NEAR(ps.p[i], 1000 * 9.81 * depth, 1e-6 * 1000 * 9.81 * 0.6);
    EXPECT_NEAR(ps.p[i], B * (std::pow(ps.rho[i] / 1000, 7) - 1), 1e-6);
  }
}

TEST(CaseBuilder, LaterEntriesReplaceAndCutRemoves) {
  const std::string setup = R"(
dimension 2; dx 0.1;
geometry
{
    water { type box; role fluid; min (0 0 0); max (1 0 1); }
    hole  { type box; role cut;   min (0 0 0); max (0.5 0 0.5); }
    block { type box; role structure; min (0.5 0 0.5); max (0.7 0 0.7); layers 1; }
}
)";
  CaseBuildResult r = build(setup);
  const ParticleStore& ps = r.particles;
  EXPECT_EQ(r.groups[1].count, 0u);
  EXPECT_EQ(ps.count(ParticleType::structure), 4u);
  EXPECT_EQ(ps.count(ParticleType::fluid), 100u - 25u - 4u);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] == 0) {
      EXPECT_FALSE(ps.x[i] < 0.5 && ps.z[i] < 0.5);
    }
  }
}

// A solid box's own lattice is fitted to it: half a spacing inside every face, whatever its size,
// and the plain lattice where the sides are whole numbers of dx.
TEST(Lattice, SolidBoxLatticeIsFittedToTheBox) {
  const double dx = 0.02;
  const auto thin = fitBoxLattice({0.17, 0, 0}, {0.2, 0, 0.8}, dx, 2, 3);  // 1.5 dx thick
  std::set<long> xs;
  for (const auto& p : thin) xs.insert(std::lround(p.x() * 1e4));
  EXPECT_EQ(xs, (std::set<long>{1775, 1925}));  // 2 columns at 0.015, 0.0075 inside each face
  EXPECT_EQ(thin.size(), 2u * 40u);
  auto whole = fitBoxLattice({0.08, 0, 0}, {0.2, 0, 0.8}, dx, 2, 100);  // every point kept
  auto plain = fillBoxLattice({0.08, 0, 0}, {0.2, 0, 0.8}, dx, 2).points;
  ASSERT_EQ(whole.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_NEAR((whole[i] - plain[i]).norm(), 0.0, 1e-12);
  // Only `layers` from each face are kept: 0.12 m = 6 columns, 2 layers -> 4 at mid-height.
  xs.clear();
  for (const auto& p : fitBoxLattice({0.08, 0, 0}, {0.2, 0, 0.8}, dx, 2, 2))
    if (p.z() > 0.1 && p.z() < 0.7) xs.insert(std::lround(p.x() * 1e4));
  EXPECT_EQ(xs, (std::set<long>{900, 1100, 1700, 1900}));
}

// The one-column paddle of the tutorials before session 7 is flagged; a thick one is not.
TEST(CaseBuilder, ThinSolidBoxWarns) {
  const std::string setup = R"(
dimension 2; dx 0.02; wallLayout { layers 3; }
geometry
{
    flume  { type box; role wall;   min (0 0 0); max (2 0 0.8); open (zMax); }
    paddle { type box; role paddle; min (0.17 0 0); max (0.2 0 0.8); }
    water  { type box; role fluid;  min (0.2 0 0); max (2 0 0.5); }
}
)";
  CaseBuildResult r = build(setup);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("'paddle' (paddle): the box is 2 particle(s) thick along x"),
            std::string::npos)
      << r.warnings[0];
  std::string thick = setup;
  thick.replace(thick.find("(0.17 0 0)"), 10, "(0.08 0 0)");
  EXPECT_TRUE(build(thick).warnings.empty());
}

TEST(CaseBuilder, ErrorsNameTheKey) {
  try {
    build("dimension 4; dx 0.1; geometry { a { type box; role fluid; min (0 0 0); max (1 0 1); } }");
    FAIL();
  } catch (const FatalIOError& e) {
    EXPECT_EQ(e.key(), "dimension");
  }
  try {
    build("dimension 2; dx 0.1; geometry { a { type sphre; role fluid; } }");
    FAIL();
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("valid: box cylinder halfSpace polygon sphere surface"),
              std::string::npos)
        << e.what();
  }
  try {
    build("dimension 2; dx 0.1; geometry { a { type box; role water; min (0 0 0); max (1 0 1); } }");
    FAIL();
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid wall structure cut"), std::string::npos) << e.what();
  }
  try {  // a level at the bed: the level is named, not the role
    build("dimension 2; dx 0.1; geometry { a { type box; role fluid; min (0 0 0); max (1 0 1); level 0; } }");
    FAIL();
  } catch (const FatalIOError& e) {
    EXPECT_EQ(e.key(), "level") << e.what();
    EXPECT_NE(std::string(e.what()).find("at or below the bottom of its shape"), std::string::npos)
        << e.what();
  }
}
