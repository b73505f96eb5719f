#include "geometry/FluidRelaxation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

#include "sph/kernels/CubicSpline.hpp"
#include "sph/kernels/WendlandC2.hpp"

namespace sph {

namespace {

// Points hashed by cells of side L (3x3(x3) cells hold every point within L).
class HashGrid {
 public:
  HashGrid(const std::vector<Vec3>& p, double L, int dim) : L_(L), dim_(dim) {
    for (std::size_t i = 0; i < p.size(); ++i) cells_[key(p[i])].push_back(static_cast<std::uint32_t>(i));
  }
  template <class F>
  void forEachCandidate(const Vec3& q, const F& f) const {
    const long long i = cell(q.x()), j = dim_ == 3 ? cell(q.y()) : 0, k = cell(q.z());
    const int dj = dim_ == 3 ? 1 : 0;
    for (long long a = i - 1; a <= i + 1; ++a)
      for (long long b = j - dj; b <= j + dj; ++b)
        for (long long c = k - 1; c <= k + 1; ++c)
          if (auto it = cells_.find(pack(a, b, c)); it != cells_.end())
            for (std::uint32_t n : it->second) f(n);
  }

 private:
  long long cell(double v) const { return static_cast<long long>(std::floor(v / L_)); }
  static long long pack(long long i, long long j, long long k) { return (i * 2000003LL + j) * 2000029LL + k; }
  long long key(const Vec3& p) const { return pack(cell(p.x()), dim_ == 3 ? cell(p.y()) : 0, cell(p.z())); }
  double L_;
  int dim_;
  std::unordered_map<long long, std::vector<std::uint32_t>> cells_;
};

template <class Kernel>
RelaxationResult relax(RelaxationPoints& pts, const RelaxationSettings& s, const Kernel& ker) {
  RelaxationResult res;
  const double dx = s.dx, h = s.h, support = Kernel::support * h;
  const double Vunit = std::pow(dx, s.dimension), cap = 0.02 * dx;
  std::vector<std::uint32_t> moving;
  for (std::size_t i = 0; i < pts.p.size(); ++i)
    if (pts.kind[i] == 1) moving.push_back(static_cast<std::uint32_t>(i));
  res.moved = moving.size();
  if (moving.empty()) return res;
  // Mirror images in the free surface, appended (kind 0) and dropped at the end.
  const std::size_t n0 = pts.p.size();
  std::vector<std::uint32_t> source;
  std::vector<double> plane;
  const auto mirror = [](const Vec3& p, double zs) { return Vec3(p.x(), p.y(), 2 * zs - p.z()); };
  for (std::size_t i = 0; i < n0 && !pts.surface.empty(); ++i) {
    const double zs = pts.surface[i];
    if (pts.kind[i] == 2 || !std::isfinite(zs)) continue;
    const Vec3 q = mirror(pts.p[i], zs);
    if (!s.allowed(q)) continue;
    source.push_back(static_cast<std::uint32_t>(i)), plane.push_back(zs);
    pts.p.push_back(q), pts.volume.push_back(pts.volume[i]), pts.kind.push_back(0), pts.zMax.push_back(q.z());
  }
  const auto followSources = [&] {
    for (std::size_t k = 0; k < source.size(); ++k) pts.p[n0 + k] = mirror(pts.p[source[k]], plane[k]);
  };
  std::vector<Vec3> start;
  for (std::uint32_t i : moving) start.push_back(pts.p[i]);
  std::vector<Vec3> step(moving.size());
  std::vector<double> nearestWall(moving.size());
  // Cells of 2h + 0.2 dx, rebuilt every 5 moves (each at most 0.02 dx): no pair within 2h missed.
  const int rebuildEvery = 5;
  const double L = support + 2 * rebuildEvery * cap;
  auto gradients = [&](const HashGrid& grid, double& mean) {
    double sum = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum)
    for (std::size_t m = 0; m < moving.size(); ++m) {
      const Vec3 pi = pts.p[moving[m]];
      Vec3 g = Vec3::Zero();
      double wall = 1e300;
      grid.forEachCandidate(pi, [&](std::uint32_t j) {
        const Vec3 d = pi - pts.p[j];
        const double r = d.norm();
        if (j == moving[m] || r >= support) return;
        if (pts.kind[j] == 2) wall = std::min(wall, r);
        g += (pts.volume[j] * Vunit * ker.gradFactor(r)) * d;  // V_j grad_i W_ij
      });
      step[m] = -0.5 * h * h * g;
      nearestWall[m] = wall;
      sum += h * g.norm();
    }
    mean = sum / double(moving.size());
  };
  std::unique_ptr<HashGrid> grid;
  for (int it = 0; it < s.iterations; ++it) {
    if (it % rebuildEvery == 0) grid = std::make_unique<HashGrid>(pts.p, L, s.dimension);
    double mean = 0;
    gradients(*grid, mean);
    if (it == 0) res.before = mean;
    // Serial: `allowed` asks the shapes, which need not be thread-safe.
    for (std::size_t m = 0; m < moving.size(); ++m) {
      Vec3 d = step[m];
      if (s.dimension == 2) d.y() = 0;
      const double n = d.norm();
      if (n > cap) d *= cap / n;
      const std::uint32_t i = moving[m];
      Vec3 q = pts.p[i] + d;
      if (q.z() > pts.zMax[i]) q.z() = std::max(pts.zMax[i], pts.p[i].z());  // no higher than zMax
      bool ok = s.allowed(q);
      if (ok && nearestWall[m] - cap < s.minWall)  // the nearest boundary particle may now be too near
        grid->forEachCandidate(q, [&](std::uint32_t j) {
          if (pts.kind[j] == 2 && (q - pts.p[j]).norm() < s.minWall) ok = false;
        });
      if (ok) pts.p[i] = q;
    }
    followSources();
  }
  {
    grid = std::make_unique<HashGrid>(pts.p, L, s.dimension);
    gradients(*grid, res.after);
  }
  pts.p.resize(n0), pts.volume.resize(n0), pts.kind.resize(n0), pts.zMax.resize(n0);
  for (std::size_t m = 0; m < moving.size(); ++m)
    res.largestDisplacement = std::max(res.largestDisplacement, (pts.p[moving[m]] - start[m]).norm() / dx);
  return res;
}

}  // namespace

RelaxationResult relaxPoints(RelaxationPoints& pts, const RelaxationSettings& s) {
  if (s.dimension == 2) {
    if (s.kernel == "cubicSpline") return relax(pts, s, CubicSpline<2>(s.h));
    return relax(pts, s, WendlandC2<2>(s.h));
  }
  if (s.kernel == "cubicSpline") return relax(pts, s, CubicSpline<3>(s.h));
  return relax(pts, s, WendlandC2<3>(s.h));
}

}  // namespace sph
