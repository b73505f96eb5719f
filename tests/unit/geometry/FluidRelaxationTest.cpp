// The relaxed start (FluidRelaxation.hpp) against a brute-force twin: the same moves from an
// all-pairs sum, so the hashed neighbour search misses no pair between its rebuilds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/FluidRelaxation.hpp"
#include "sph/kernels/WendlandC2.hpp"

using namespace sph;

namespace {

// One relaxation by all pairs, as relaxPoints does it.
void bruteForce(RelaxationPoints& pts, const RelaxationSettings& s) {
  const WendlandC2<3> ker(s.h);
  const double support = 2 * s.h, cap = 0.02 * s.dx, V = std::pow(s.dx, 3);
  const std::size_t n0 = pts.p.size();
  std::vector<std::size_t> source;  // the mirror images in the free surface, appended
  for (std::size_t i = 0; i < n0; ++i)
    if (pts.kind[i] != 2 && std::isfinite(pts.surface[i]) &&
        s.allowed(Vec3(pts.p[i].x(), pts.p[i].y(), 2 * pts.surface[i] - pts.p[i].z()))) {
      source.push_back(i);
      pts.p.emplace_back(pts.p[i].x(), pts.p[i].y(), 2 * pts.surface[i] - pts.p[i].z());
      pts.volume.push_back(pts.volume[i]), pts.kind.push_back(0);
    }
  const std::size_t n = pts.p.size();
  for (int it = 0; it < s.iterations; ++it) {
    std::vector<Vec3> step(n, Vec3::Zero());
    std::vector<double> wall(n, 1e300);
    for (std::size_t i = 0; i < n; ++i) {
      if (pts.kind[i] != 1) continue;
      Vec3 g = Vec3::Zero();
      for (std::size_t j = 0; j < n; ++j) {
        const Vec3 d = pts.p[i] - pts.p[j];
        const double r = d.norm();
        if (j == i || r >= support) continue;
        if (pts.kind[j] == 2) wall[i] = std::min(wall[i], r);
        g += (pts.volume[j] * V * ker.gradFactor(r)) * d;
      }
      step[i] = -0.5 * s.h * s.h * g;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (pts.kind[i] != 1) continue;
      Vec3 d = step[i];
      if (d.norm() > cap) d *= cap / d.norm();
      Vec3 q = pts.p[i] + d;
      if (q.z() > pts.zMax[i]) q.z() = std::max(pts.zMax[i], pts.p[i].z());
      bool ok = s.allowed(q);
      for (std::size_t j = 0; ok && j < n; ++j)
        if (pts.kind[j] == 2 && (q - pts.p[j]).norm() < s.minWall) ok = false;
      if (ok) pts.p[i] = q;
    }
    for (std::size_t k = 0; k < source.size(); ++k)
      pts.p[n0 + k] =
          Vec3(pts.p[source[k]].x(), pts.p[source[k]].y(), 2 * pts.surface[source[k]] - pts.p[source[k]].z());
  }
  pts.p.resize(n0), pts.volume.resize(n0), pts.kind.resize(n0);
}

}  // namespace

TEST(FluidRelaxation, MatchesABruteForceTwin) {
  // A jittered lattice of 12^3 points over a bed of boundary particles, a sphere of fixed
  // fluid in its middle, a free surface at z = 0.24 above all but the corner x, y > 0.18; the
  // rest moves, held at z = 0.23 and never into the column x, y < 0.03, nor nearer the bed than
  // 0.75 dx. The bed is light (V = 0.3 dx^3), so it draws the fluid down and that refusal acts
  // (mutations: no skin below 2h, no refusals, no minWall refusal, or images that stay put, fail it).
  const double dx = 0.02;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx);
  RelaxationPoints pts;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = -2; k < 12; ++k) {
        const Vec3 p((i + 0.5) * dx + jitter(rng), (j + 0.5) * dx + jitter(rng),
                     (k + 0.5) * dx + (k < 0 ? 0 : jitter(rng)));
        const bool fixedFluid = (p - Vec3(0.12, 0.12, 0.12)).norm() < 0.05;
        pts.p.push_back(p);
        pts.volume.push_back(k < 0 ? 0.3 : 1.0);
        pts.kind.push_back(k < 0 ? 2 : fixedFluid ? 0 : 1);
        pts.zMax.push_back(k < 0 ? p.z() : 0.23);
        pts.surface.push_back(k < 0 || (p.x() > 0.18 && p.y() > 0.18) ? std::nan("") : 0.24);
      }
  RelaxationSettings s;
  s.dx = dx, s.h = 1.5 * dx, s.dimension = 3, s.iterations = 23, s.minWall = 0.75 * dx;
  s.allowed = [](const Vec3& q) { return q.x() > 0.03 || q.y() > 0.03; };
  RelaxationPoints twin = pts;
  const RelaxationResult res = relaxPoints(pts, s);
  bruteForce(twin, s);
  double worst = 0;
  for (std::size_t i = 0; i < pts.p.size(); ++i) {
    worst = std::max(worst, (pts.p[i] - twin.p[i]).norm());
    if (pts.kind[i] != 1) {
      EXPECT_EQ((pts.p[i] - twin.p[i]).norm(), 0.0);
    }
  }
  std::printf(
      "  %zu moving, mean h|grad C| %.4f -> %.4f, largest move %.3f dx; largest difference from the twin "
      "%.2e m\n",
      res.moved, res.before, res.after, res.largestDisplacement, worst);
  EXPECT_GT(res.largestDisplacement, 0.1);  // the points did move
  EXPECT_LT(res.after, res.before);
  EXPECT_LT(worst, 1e-12);
}
