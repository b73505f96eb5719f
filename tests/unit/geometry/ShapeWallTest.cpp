// Issue 4, must show "walls": layer count and spacing on curved walls; minimum fluid–wall
// distance >= dx/2; no hole: a fluid particle near a wall sees as much boundary in its kernel
// as next to a flat box wall, or, on a convex wall, as continuous layers of the same shape
// would give (kernel sums, Wendland C2, h = 1.5 dx).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>

#include "GeometryTestUtils.hpp"

using namespace sph;
using namespace sph::test;

namespace {

std::vector<Vec3> boundary(const ParticleStore& ps) { return positions(ps, false); }

// Boundary kernel sum sum_j V_j W_ij (V = m / rho0) at a point `delta` from a flat wall of
// the default layout (layers at dx/2 and 3dx/2, the second staggered), the smallest over the
// point's positions along the wall.
double flatWallSum(double delta, double dx, double h) {
  double worst = 1e300;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const Vec3 x(a * dx / 4, b * dx / 4, delta);
      double s = 0;
      for (int layer = 0; layer < 2; ++layer)
        for (int i = -5; i <= 5; ++i)
          for (int j = -5; j <= 5; ++j) {
            const double o = layer == 0 ? 0.5 * dx : 0.0;
            const Vec3 q(i * dx + o, j * dx + o, -(0.5 + layer) * dx);
            s += dx * dx * dx * wendland((x - q).norm(), h, 3);
          }
      worst = std::min(worst, s);
    }
  return worst;
}

// The same sum for continuous layers: the two planes at dx/2 and 3dx/2 below the point, each
// holding the volume dx³ per dx² evenly (the integral of W over them, times dx).
double flatContinuousSum(double delta, double dx, double h) {
  double s = 0;
  const int n = 2000;
  for (int layer = 0; layer < 2; ++layer)
    for (int i = 0; i < n; ++i) {
      const double rho = (i + 0.5) * 2 * h / n, z = delta + (0.5 + layer) * dx;
      s += 2 * std::numbers::pi * rho * (2 * h / n) * dx * wendland(std::hypot(rho, z), h, 3);
    }
  return s;
}

// Continuous layers of a curved wall: quadrature points (spacing about dx/8) of the offset
// surfaces at dx/2 and 3dx/2 with weights area·dx, the volume one particle per dx² holds.
struct ContinuousLayers {
  std::vector<Vec3> p;
  std::vector<double> w;
};

// A sphere tank of radius R about the origin (layers outside): Fibonacci points.
ContinuousLayers sphereLayers(double R, double dx) {
  ContinuousLayers c;
  for (int k = 0; k < 2; ++k) {
    const double r = R + (0.5 + k) * dx, area = 4 * std::numbers::pi * r * r;
    const int n = static_cast<int>(16 * area / (dx * dx));
    for (int i = 0; i < n; ++i) {
      const double z = 1 - (2 * i + 1.0) / n, s = std::sqrt(1 - z * z), phi = i * 2.399963229728653;
      c.p.emplace_back(r * s * std::cos(phi), r * s * std::sin(phi), r * z);
      c.w.push_back(area * dx / n);
    }
  }
  return c;
}

// A torus about the z axis (major radius Rm, tube radius r) rotated by `rot` (layers inside).
ContinuousLayers torusLayers(double Rm, double r, const Eigen::Matrix3d& rot, double dx) {
  ContinuousLayers c;
  for (int k = 0; k < 2; ++k) {
    const double t = r - (0.5 + k) * dx;
    const int nu = static_cast<int>(2 * std::numbers::pi * (Rm + t) / dx * 4),
              nv = static_cast<int>(2 * std::numbers::pi * t / dx * 4);
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const double u = 2 * std::numbers::pi * (i + 0.5) / nu, v = 2 * std::numbers::pi * (j + 0.5) / nv;
        const double rho = Rm + t * std::cos(v);
        c.p.push_back(rot * Vec3(rho * std::cos(u), rho * std::sin(u), t * std::sin(v)));
        c.w.push_back(rho * t * (2 * std::numbers::pi / nu) * (2 * std::numbers::pi / nv) * dx);
      }
  }
  return c;
}

// A capped cylinder tank from the origin to `a`, radius R (layers outside): the side, the end
// discs and the rounded rims of the offset surfaces.
ContinuousLayers cylinderLayers(const Vec3& a, double R, double dx) {
  ContinuousLayers c;
  const double L = a.norm();
  const Vec3 u = a / L, e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  const double s = dx / 4;
  auto ring = [&](double t, double rho, double weightPerLength) {  // a circle about the axis
    const int n = std::max(1, static_cast<int>(2 * std::numbers::pi * rho / s));
    for (int i = 0; i < n; ++i) {
      const double th = 2 * std::numbers::pi * (i + 0.5) / n;
      c.p.push_back(t * u + rho * (std::cos(th) * e1 + std::sin(th) * e2));
      c.w.push_back(weightPerLength * 2 * std::numbers::pi * rho / n);
    }
  };
  for (int k = 0; k < 2; ++k) {
    const double d = (0.5 + k) * dx;
    const int nt = static_cast<int>(L / s), nr = static_cast<int>(R / s),
              nf = static_cast<int>(std::numbers::pi / 2 * d / s) + 1;
    for (int i = 0; i < nt; ++i) ring((i + 0.5) * L / nt, R + d, L / nt * dx);
    for (int i = 0; i < nr; ++i)
      for (double t : {-d, L + d}) ring(t, (i + 0.5) * R / nr, R / nr * dx);
    for (int i = 0; i < nf; ++i) {
      const double phi = (i + 0.5) * std::numbers::pi / 2 / nf;
      for (double t : {-d * std::sin(phi), L + d * std::sin(phi)})
        ring(t, R + d * std::cos(phi), d * std::numbers::pi / 2 / nf * dx);
    }
  }
  return c;
}

struct Support {
  double raw = 1e300;     // the smallest ratio of the boundary sum to the flat wall's
  double layout = 1e300;  // the same, the wall's shape divided out (below)
  std::size_t n = 0;      // fluid particles measured
};

// Boundary support of each fluid particle within dx of the wall's surface (wallDistance < 0 on
// the fluid's side): its boundary kernel sum over that of a flat wall at the same distance
// (`raw`). A concave wall gives more than a flat one, a convex one less, by its shape alone; the
// `layout` ratio divides that out: the boundary sum over that of the wall's continuous layers
// (`layers`; none: the flat wall's), over the same ratio at the flat wall. Both are 1 at a flat
// wall; a hole in the layers lowers both (0.5). The smallest of every `stride`-th particle.
template <class Distance>
Support boundarySupport(const ParticleStore& ps, double h, const Distance& wallDistance, int stride = 1,
                        const ContinuousLayers* layers = nullptr) {
  std::vector<Vec3> wall;
  std::vector<double> vol;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] != 0) wall.emplace_back(ps.x[i], ps.y[i], ps.z[i]), vol.push_back(ps.mass[i] / 1000);
  Grid g(wall, 2 * h);
  std::unique_ptr<Grid> gc;
  if (layers) gc = std::make_unique<Grid>(layers->p, 2 * h);
  Support s;
  std::size_t fluidIndex = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.type[i] != 0 || fluidIndex++ % stride != 0) continue;
    const Vec3 x(ps.x[i], ps.y[i], ps.z[i]);
    const double delta = -wallDistance(x), d0 = std::max(delta, 0.0);
    if (delta > ps.dx) continue;
    double b = 0;
    g.forNear(x, [&](std::size_t j, const Vec3& q) { b += vol[j] * wendland((x - q).norm(), h, 3); });
    const double flat = flatWallSum(d0, ps.dx, h), flatContinuous = flatContinuousSum(d0, ps.dx, h);
    double continuous = flatContinuous;
    if (gc) {
      continuous = 0;
      gc->forNear(x, [&](std::size_t j, const Vec3& q) {
        continuous += layers->w[j] * wendland((x - q).norm(), h, 3);
      });
    }
    s.raw = std::min(s.raw, b / flat);
    s.layout = std::min(s.layout, (b / continuous) / (flat / flatContinuous));
    ++s.n;
  }
  return s;
}

double sphereDistance(const Vec3& y) { return y.norm() - 0.2; }

}  // namespace

TEST(ShapeWall, SphereTankLayersLieAtTheirOffsetsWithoutHoles) {
  const double R = 0.2, dx = 0.01;
  for (const auto& [layers, spacing] : {std::pair{2, 1.0}, std::pair{3, 0.5}}) {
    char s[300];
    std::snprintf(s, sizeof s,
                  "dimension 3; dx 0.01; wallLayout { layers %d; layerSpacing %g; } geometry {"
                  " tank { type sphere; role wall; centre (0 0 0); radius 0.2; }"
                  " water { type sphere; role fluid; centre (0 0 0); radius 0.2; } }",
                  layers, spacing);
    auto r = buildFrom(s);
    std::vector<std::vector<Vec3>> layer(layers);
    for (const auto& p : boundary(r.particles)) {
      const double k = ((p.norm() - R) / dx - 0.5) / spacing;  // layer index from the offset
      ASSERT_NEAR(k, std::round(k), 1e-6) << "off the layers at " << p.transpose();
      ASSERT_GE(k, -0.5);
      ASSERT_LT(k, layers - 0.5);
      layer[static_cast<std::size_t>(std::lround(k))].push_back(p);
    }
    for (int k = 0; k < layers; ++k) {
      const double Rk = R + (0.5 + k * spacing) * dx, area = 4 * std::numbers::pi * Rk * Rk;
      const auto& L = layer[static_cast<std::size_t>(k)];
      std::printf("  layers %d spacing %g: layer %d at R + %.2f dx, %zu particles, area/dx^2 = %.0f\n",
                  layers, spacing, k, (0.5 + k * spacing), L.size(), area / (dx * dx));
      // One particle per dx² of the layer's surface (the count is set from the layer's area:
      // 1.000 measured); none closer than dx/2 to another.
      EXPECT_NEAR(L.size() / (area / (dx * dx)), 1.0, 0.01);
      EXPECT_GE(minDistance(L, L.size() > 1 ? std::vector<Vec3>(L.begin() + 1, L.end()) : L, dx) +
                    (L.size() > 1 ? 0 : dx),
                0.0);
      Grid g(L, dx);
      std::size_t tooClose = 0;
      for (std::size_t i = 0; i < L.size(); ++i)
        g.forNear(L[i],
                  [&](std::size_t j, const Vec3& q) { tooClose += j != i && (L[i] - q).norm() < 0.5 * dx; });
      EXPECT_EQ(tooClose, 0u);
      // No hole: every point of the layer's surface has a particle of the layer within 0.85 dx
      // (0.72-0.79 dx measured).
      std::mt19937 rng(7);
      std::normal_distribution<double> n01;
      double worst = 0;
      for (int t = 0; t < 5000; ++t) {
        const Vec3 q = Vec3(n01(rng), n01(rng), n01(rng)).normalized() * Rk;
        double d = 1e300;
        g.forNear(q, [&](std::size_t, const Vec3& p) { d = std::min(d, (p - q).norm()); });
        worst = std::max(worst, d);
      }
      std::printf("    largest distance from the layer's surface to its nearest particle %.3f dx\n",
                  worst / dx);
      EXPECT_LT(worst, 0.85 * dx);
    }
  }
}

TEST(ShapeWall, TiltedCylinderStructureLayersInside) {
  const double dx = 0.01, R = 0.1;
  auto r = buildFrom(
      "dimension 3; dx 0.01; geometry { pile { type cylinder; role structure; point1 (0 0 0); point2 (0.2 "
      "0.1 0.4);"
      " radius 0.1; } water { type box; role fluid; min (1 1 1); max (1.1 1.1 1.1); } }");
  const Vec3 a = Vec3(0.2, 0.1, 0.4);
  const Vec3 u = a.normalized();
  std::size_t counts[2] = {0, 0};
  EXPECT_EQ(r.particles.type[0], static_cast<std::uint8_t>(ParticleType::structure));
  for (const auto& p : boundary(r.particles)) {
    const double t = p.dot(u), dr = (p - t * u).norm() - R, da = std::abs(t - a.norm() / 2) - a.norm() / 2;
    const double sd = std::max(dr, da);  // inside: the signed distance of a capped cylinder
    const double k = -sd / dx - 0.5;
    ASSERT_NEAR(k, std::round(k), 1e-4) << p.transpose();
    ASSERT_TRUE(std::lround(k) == 0 || std::lround(k) == 1) << k;
    counts[std::lround(k)]++;
  }
  EXPECT_GT(counts[0], 0u);
  EXPECT_GT(counts[1], 0u);
}

TEST(ShapeWall, FluidKeepsHalfDxFromEveryWallAndEntriesNeverOverlap) {
  const auto dir = caseFolder("wallDistance");
  writeStlBinary(dir / "constant/geometry/ring.stl", torus(0.12, 0.05, 120, 60));
  const std::vector<std::string> scenes = {
      "geometry { tank { type sphere; role wall; centre (0 0 0); radius 0.2; }"
      " water { type sphere; role fluid; centre (0 0 0); radius 0.2; level 0.1; } }",
      "geometry { tank { type box; role wall; min (-0.3 -0.3 0); max (0.3 0.3 0.4); open (zMax); }"
      " pile { type cylinder; role structure; point1 (0 0 -0.05); point2 (0.1 0.05 0.45); radius 0.06; }"
      " water { type box; role fluid; min (-0.3 -0.3 0); max (0.3 0.3 0.4); level 0.25; } }",
      "geometry { tank { type box; role wall; min (-0.3 -0.3 0); max (0.3 0.3 0.4); open (zMax); }"
      " water { type box; role fluid; min (-0.3 -0.3 0); max (0.3 0.3 0.4); level 0.3; }"
      " ring { type surface; role structure; file \"ring.stl\"; rotate (30 0 0); translate (0 0 0.18); } }"};
  for (const auto& scene : scenes) {
    auto r = buildFrom("dimension 3; dx 0.01; " + scene, dir);
    const double d = minDistance(positions(r.particles, true), boundary(r.particles), 0.02);
    std::printf("  min fluid-wall distance %.3f dx (%zu fluid, %zu boundary)\n", d / 0.01,
                r.particles.count(ParticleType::fluid),
                r.particles.size() - r.particles.count(ParticleType::fluid));
    EXPECT_GE(d, 0.5 * 0.01);
    // Particles of different entries: none closer than dx/2, except a wall's particles in the
    // skin of a structure that goes through it (the pile's foot in the bed), none closer than dx/4.
    const ParticleStore& ps = r.particles;
    std::vector<Vec3> all;
    for (std::size_t i = 0; i < ps.size(); ++i) all.emplace_back(ps.x[i], ps.y[i], ps.z[i]);
    Grid g(all, 0.01);
    std::size_t overlaps = 0, seam = 0;
    for (std::size_t i = 0; i < all.size(); ++i)
      g.forNear(all[i], [&](std::size_t j, const Vec3& q) {
        if (ps.group[j] == ps.group[i] || (all[i] - q).norm() >= 0.5 * 0.01) return;
        const auto w = static_cast<std::uint8_t>(ParticleType::wall),
                   st = static_cast<std::uint8_t>(ParticleType::structure);
        const bool wallAndBody =
            (ps.type[i] == w && ps.type[j] == st) || (ps.type[j] == w && ps.type[i] == st);
        if (wallAndBody && (all[i] - q).norm() >= 0.25 * 0.01)
          ++seam;
        else
          ++overlaps;
      });
    std::printf("  pairs of entries closer than dx/2: %zu at a body's seam with a wall, %zu others\n",
                seam / 2, overlaps / 2);
    EXPECT_EQ(overlaps, 0u);
  }
}

TEST(ShapeWall, BodyThroughTheBedLeavesNoHoleAtItsFoot) {
  // verticalCylinder3D's cylinder (radius 0.23 m, dx 0.05) going down through the bed of a
  // 1.2 m tank: the largest empty ball centred in the bed's layers (z = -dx/2, -dx, -3dx/2) near
  // the cylinder, against the bed's own (0.707 dx at the centre of a lattice cell). Measured:
  // 0.72 / 0.74 / 0.73 dx; 0.90 / 0.79 / 0.82 dx when a body removed every earlier particle
  // inside it (the bed's ragged cut 1.4 dx from the cylinder's outer layer on the axes), through
  // which densityFromPressure walls let the still water out (bin/validate cylinderSeam).
  const double dx = 0.05, R = 0.23;
  auto r = buildFrom(
      "dimension 3; dx 0.05; geometry { tank { type box; role wall; min (0 0 0); max (1.2 1.2 0.8);"
      " open (zMax); } pile { type cylinder; role structure; point1 (0.6 0.6 -0.15); point2 (0.6 0.6 0.8);"
      " radius 0.23; } water { type box; role fluid; min (0 0 0); max (1.2 1.2 0.5); } }");
  const std::vector<Vec3> b = boundary(r.particles);
  Grid g(b, dx);
  for (double z : {-0.5 * dx, -dx, -1.5 * dx}) {
    double worst = 0;
    for (int i = 0; i < 2000; ++i)
      for (int k = 0; k <= 40; ++k) {
        const double t = 2 * std::numbers::pi * i / 2000, rr = R - dx + 3 * dx * k / 40;
        const Vec3 p(0.6 + rr * std::cos(t), 0.6 + rr * std::sin(t), z);
        double d = dx;
        g.forNear(p, [&](std::size_t, const Vec3& q) { d = std::min(d, (p - q).norm()); });
        worst = std::max(worst, d);
      }
    std::printf("  z = %.3f: largest empty ball at the foot %.3f dx\n", z, worst / dx);
    EXPECT_LT(worst, 0.76 * dx) << "z = " << z;
  }
}

TEST(ShapeWall, KernelSumsShowFullBoundarySupportNearCurvedWalls) {
  // Measured (dx = 0.01, every third fluid particle within dx of the wall), raw / layout:
  // box 1.00 / 1.00, sphere tank (radius 20 dx) 1.02 / 0.97, tilted cylinder tank 0.97 / 0.94
  // (the smallest layout ratio at a rim, where the side meets an end cap), STL torus structure
  // (tube radius 6 dx) 0.83 / 0.97; with the earlier cover (12 short-range push steps, no set
  // count) 0.81 / 0.76, 0.90 / 0.87 and 0.64 / 0.73. The torus' raw ratio is bounded by its
  // shape: continuous layers on a convex tube of radius 6 dx give 0.855 of the flat wall's sum
  // on its outer equator (the fluid around it makes up the rest of the kernel), so on a convex
  // body the layout ratio is the one that shows a hole.
  const double h = 1.5 * 0.01, dx = 0.01;
  const auto dir = caseFolder("kernelSums");
  writeStlAscii(dir / "constant/geometry/ring.stl", torus(0.12, 0.06, 160, 80));
  {  // The reference: a box tank's flat walls, away from its edges.
    auto r = buildFrom(
        "dimension 3; dx 0.01; geometry { tank { type box; role wall; min (0 0 0); max (0.2 0.2 0.2); }"
        " water { type box; role fluid; min (0 0 0); max (0.2 0.2 0.2); } }");
    const Support s = boundarySupport(r.particles, h, [](const Vec3& y) {
      const Vec3 c = y.cwiseMax(Vec3::Zero()).cwiseMin(Vec3::Constant(0.2));
      const double inner = std::min({y.x(), y.y(), y.z(), 0.2 - y.x(), 0.2 - y.y(), 0.2 - y.z()});
      return (y - c).norm() > 0 ? (y - c).norm() : -inner;
    });
    std::printf("  box tank: smallest boundary support %.4f, of the layout %.4f\n", s.raw, s.layout);
    EXPECT_GT(s.raw, 0.99);
  }
  {
    auto r = buildFrom(
        "dimension 3; dx 0.01; geometry { tank { type sphere; role wall; centre (0 0 0); radius 0.2; }"
        " water { type sphere; role fluid; centre (0 0 0); radius 0.2; } }");
    const ContinuousLayers c = sphereLayers(0.2, dx);
    const Support s = boundarySupport(r.particles, h, sphereDistance, 3, &c);
    std::printf("  sphere tank: smallest boundary support of %zu fluid particles %.4f, of the layout %.4f\n",
                s.n, s.raw, s.layout);
    EXPECT_GE(s.raw, 0.95);
    EXPECT_GE(s.layout, 0.9);
  }
  {
    const Vec3 a(0.1, 0.1, 0.3);
    auto r = buildFrom(
        "dimension 3; dx 0.01; geometry { tank { type cylinder; role wall; point1 (0 0 0); point2 (0.1 0.1 "
        "0.3);"
        " radius 0.12; } water { type cylinder; role fluid; point1 (0 0 0); point2 (0.1 0.1 0.3); radius "
        "0.12; } }");
    const ContinuousLayers c = cylinderLayers(a, 0.12, dx);
    const Support s = boundarySupport(
        r.particles, h,
        [&](const Vec3& y) {
          const Vec3 u = a.normalized();
          const double t = y.dot(u), dr = (y - t * u).norm() - 0.12,
                       da = std::abs(t - a.norm() / 2) - a.norm() / 2;
          return std::min(std::max(dr, da), 0.0) + std::hypot(std::max(dr, 0.0), std::max(da, 0.0));
        },
        3, &c);
    std::printf(
        "  tilted cylinder tank: smallest boundary support of %zu fluid particles %.4f, of the layout %.4f\n",
        s.n, s.raw, s.layout);
    EXPECT_GE(s.raw, 0.9);
    EXPECT_GE(s.layout, 0.9);
  }
  {
    auto r = buildFrom(
        "dimension 3; dx 0.01; geometry { water { type box; role fluid; min (-0.3 -0.3 -0.2); max (0.3 0.3 "
        "0.2); }"
        " ring { type surface; role structure; file \"ring.stl\"; rotate (30 0 0); } }",
        dir);
    const Eigen::Matrix3d rot =
        Eigen::AngleAxisd(30 * std::numbers::pi / 180, Vec3::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d back = rot.transpose();
    const ContinuousLayers c = torusLayers(0.12, 0.06, rot, dx);
    const Support s = boundarySupport(
        r.particles, h,
        [&](const Vec3& y) {
          const Vec3 l = back * y;                                           // the torus' own frame
          return 0.06 - std::hypot(std::hypot(l.x(), l.y()) - 0.12, l.z());  // > 0 inside the body
        },
        3, &c);
    std::printf(
        "  STL torus structure: smallest boundary support of %zu fluid particles %.4f, of the layout %.4f\n",
        s.n, s.raw, s.layout);
    EXPECT_GE(s.raw, 0.8);
    EXPECT_GE(s.layout, 0.9);
    // Each layer of the solid body holds one particle per dx² of its surface (1.000 measured).
    std::size_t count[2] = {0, 0};
    for (const auto& p : boundary(r.particles)) {
      const Vec3 l = back * p;
      const double depth = 0.06 - std::hypot(std::hypot(l.x(), l.y()) - 0.12, l.z());
      count[std::clamp<long>(std::lround(depth / dx - 0.5), 0, 1)]++;
    }
    for (int k = 0; k < 2; ++k) {
      const double area = 4 * std::numbers::pi * std::numbers::pi * 0.12 * (0.06 - (0.5 + k) * dx);
      std::printf("    layer %d: %zu particles, area/dx^2 = %.0f\n", k, count[k], area / (dx * dx));
      EXPECT_NEAR(count[k] / (area / (dx * dx)), 1.0, 0.01);
    }
  }
}

TEST(ShapeWall, KernelSumDetectsAHoleInTheWall) {
  // The check can fail: a hole of radius 1.5 dx in the sphere tank's layers.
  const double h = 1.5 * 0.01;
  auto r = buildFrom(
      "dimension 3; dx 0.01; geometry { tank { type sphere; role wall; centre (0 0 0); radius 0.2; }"
      " water { type sphere; role fluid; centre (0 0 0); radius 0.2; } }");
  ParticleStore& ps = r.particles;
  std::vector<std::uint8_t> hole(ps.size(), 0);
  const Vec3 c(0, 0, -0.21);
  for (std::size_t i = 0; i < ps.size(); ++i)
    hole[i] = ps.type[i] != 0 && (Vec3(ps.x[i], ps.y[i], ps.z[i]) - c).norm() < 1.5 * 0.01;
  ps.eraseFlagged(hole);
  const ContinuousLayers layers = sphereLayers(0.2, 0.01);
  const Support s = boundarySupport(ps, h, sphereDistance, 1, &layers);
  std::printf("  sphere tank with a hole: smallest boundary support %.4f, of the layout %.4f\n", s.raw,
              s.layout);
  EXPECT_LT(s.raw, 0.75);
  EXPECT_LT(s.layout, 0.75);
}
