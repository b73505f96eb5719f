#include "geometry/Lattice.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace sph {

namespace {
// Number of lattice points start + i·dx within [lo, hi] (tolerant to round-off).
long countAlong(double start, double hi, double dx) {
  return static_cast<long>(std::floor((hi - start) / dx + 1e-9)) + 1;
}

struct Key {
  long a, b, c;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    return std::hash<long>()(k.a * 73856093L ^ k.b * 19349663L ^ k.c * 83492791L);
  }
};
}  // namespace

FittedPoints fillBoxLattice(const Vec3& min, const Vec3& max, double dx, int dimension,
                            const std::array<std::vector<double>, 3>& planes) {
  // Per axis the coordinates and spacings (in dx) of the pieces' points.
  std::array<std::vector<std::pair<double, double>>, 3> along;
  for (int a = 0; a < 3; ++a) {
    if (dimension == 2 && a == 1) {
      along[1] = {{0.0, 1.0}};
      continue;
    }
    std::vector<double> b{min[a]};
    for (double c : planes[std::size_t(a)])
      if (c > min[a] + 1e-9 * dx && c < max[a] - 1e-9 * dx) b.push_back(c);
    b.push_back(max[a]);
    std::sort(b.begin(), b.end());
    for (std::size_t k = 0; k + 1 < b.size(); ++k) {
      const double len = b[k + 1] - b[k];
      long n = std::lround(len / dx);
      if (b.size() == 2) n = std::max(1L, n);  // a whole box: as fitBoxCounts
      for (long i = 0; i < n; ++i)
        along[std::size_t(a)].emplace_back(b[k] + (double(i) + 0.5) * (len / double(n)),
                                           len / double(n) / dx);
    }
  }
  FittedPoints f;
  for (const auto& [z, fz] : along[2])
    for (const auto& [y, fy] : along[1])
      for (const auto& [x, fx] : along[0]) {
        f.points.emplace_back(x, y, z);
        f.volume.push_back(fx * fy * fz);
      }
  return f;
}

std::array<long, 3> fitBoxCounts(const Vec3& min, const Vec3& max, double dx, int dimension) {
  std::array<long, 3> n{1, 1, 1};
  for (int a = 0; a < 3; ++a)
    if (dimension == 3 || a != 1) n[std::size_t(a)] = std::max(1L, std::lround((max[a] - min[a]) / dx));
  return n;
}

std::vector<Vec3> fitBoxLattice(const Vec3& min, const Vec3& max, double dx, int dimension, int layers) {
  const std::array<long, 3> n = fitBoxCounts(min, max, dx, dimension);
  std::array<double, 3> step{0, 0, 0};
  for (int a = 0; a < 3; ++a) step[std::size_t(a)] = (max[a] - min[a]) / double(n[std::size_t(a)]);
  const auto fromFace = [&](int a, long i) {
    return dimension == 2 && a == 1 ? layers : std::min(i, n[std::size_t(a)] - 1 - i);
  };
  std::vector<Vec3> pts;
  for (long k = 0; k < n[2]; ++k)
    for (long j = 0; j < n[1]; ++j)
      for (long i = 0; i < n[0]; ++i) {
        if (std::min({fromFace(0, i), fromFace(1, j), fromFace(2, k)}) >= layers) continue;
        pts.emplace_back(min.x() + (double(i) + 0.5) * step[0],
                         dimension == 3 ? min.y() + (double(j) + 0.5) * step[1] : 0.0,
                         min.z() + (double(k) + 0.5) * step[2]);
      }
  return pts;
}

std::vector<Vec3> boxWallLattice(const Vec3& min, const Vec3& max, double dx, int dimension,
                                 const WallLayout& layout) {
  std::vector<Vec3> pts;
  std::unordered_set<Key, KeyHash> seen;
  const double q = dx / 64;  // de-duplication resolution
  auto add = [&](const Vec3& p) {
    Key k{std::lround(p.x() / q), std::lround(p.y() / q), std::lround(p.z() / q)};
    if (seen.insert(k).second) pts.push_back(p);
  };
  const std::array<int, 3> axes = {0, 1, 2};
  for (int layer = 0; layer < layout.layers; ++layer) {
    const double d = (0.5 + layer * layout.layerSpacing) * dx;
    // Tangential offset: unstaggered layers sit on the fluid lattice (dx/2 from min).
    const double offset = (layout.stagger && layer % 2 == 1) ? 0.0 : dx / 2;
    for (int axis : axes) {
      if (dimension == 2 && axis == 1) continue;
      for (int side = 0; side < 2; ++side) {
        if (layout.open[2 * axis + side]) continue;
        const double normalCoord = side == 0 ? min[axis] - d : max[axis] + d;
        // The face spans the grown box along the tangential axes, except toward open faces.
        std::array<double, 3> lo{}, hi{}, start{};
        std::array<long, 3> n{1, 1, 1};
        std::array<bool, 3> extra{false, false, false};
        for (int t : axes) {
          if (t == axis || (dimension == 2 && t == 1)) continue;
          lo[t] = layout.open[2 * t] ? min[t] : min[t] - d;
          hi[t] = layout.open[2 * t + 1] ? max[t] : max[t] + d;
          // First lattice point min + offset + m·dx at or above lo.
          const double m = std::ceil((lo[t] - (min[t] + offset)) / dx - 1e-9);
          start[t] = min[t] + offset + m * dx;
          n[t] = countAlong(start[t], hi[t], dx);
          // A side that is not a whole number of dx leaves the last point short of the grown
          // box's edge; more than dx/2 short, one more point on the edge closes the corner
          // column where two faces meet (else fluid went down it and under the bed).
          extra[t] = hi[t] - (start[t] + double(n[t] - 1) * dx) > 0.5 * dx * (1 + 1e-6);
          n[t] += extra[t];
        }
        for (long a = 0; a < n[0]; ++a)
          for (long b = 0; b < n[1]; ++b)
            for (long c = 0; c < n[2]; ++c) {
              Vec3 p;
              const long idx[3] = {a, b, c};
              for (int t : axes) p[t] = extra[t] && idx[t] == n[t] - 1 ? hi[t] : start[t] + idx[t] * dx;
              p[axis] = normalCoord;
              if (dimension == 2) p.y() = 0;
              add(p);
            }
      }
    }
  }
  return pts;
}

}  // namespace sph
