#include "geometry/surface/SelfIntersection.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/Types.hpp"

namespace sph {

namespace {

// Whether segment pq crosses the inside of triangle abc (Möller–Trumbore; touching within a
// relative tolerance does not count).
bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double eps = 1e-9;
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) <= eps * d.norm() * e1.norm() * e2.norm()) return false;  // parallel or coplanar
  const Vec3 s = p - a;
  const double u = s.dot(h) / det;
  if (u <= eps || u >= 1 - eps) return false;
  const Vec3 qv = s.cross(e1);
  const double v = d.dot(qv) / det;
  if (v <= eps || u + v >= 1 - eps) return false;
  const double t = e2.dot(qv) / det;
  return t > eps && t < 1 - eps;
}

bool trianglesCross(const std::array<Vec3, 3>& s, const std::array<Vec3, 3>& t) {
  for (int k = 0; k < 3; ++k)
    if (segmentCrossesTriangle(s[k], s[(k + 1) % 3], t[0], t[1], t[2]) ||
        segmentCrossesTriangle(t[k], t[(k + 1) % 3], s[0], s[1], s[2]))
      return true;
  return false;
}

}  // namespace

CrossingPair findCrossingTriangles(vtkPolyData* surface, std::size_t limit) {
  const vtkIdType n = surface->GetNumberOfPolys();
  std::vector<std::array<Vec3, 3>> tri(static_cast<std::size_t>(n));
  std::vector<std::array<vtkIdType, 3>> ids(static_cast<std::size_t>(n));
  double edge = 0;
  for (vtkIdType c = 0; c < n; ++c) {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    for (int k = 0; k < 3; ++k) {
      double x[3];
      surface->GetPoint(pts[k], x);
      tri[static_cast<std::size_t>(c)][k] = Vec3(x[0], x[1], x[2]);
      ids[static_cast<std::size_t>(c)][k] = pts[k];
    }
    const auto& t = tri[static_cast<std::size_t>(c)];
    edge += (t[1] - t[0]).norm() + (t[2] - t[1]).norm() + (t[0] - t[2]).norm();
  }
  CrossingPair result;
  if (n < 2) return result;
  // Triangles binned on a grid of about two mean edges; pairs tested once per shared cell.
  const double cell = 2 * edge / (3.0 * static_cast<double>(n));
  auto cellOf = [&](double v) { return static_cast<long long>(std::floor(v / cell)); };
  std::unordered_map<long long, std::vector<std::uint32_t>> grid;
  for (std::size_t t = 0; t < tri.size(); ++t) {
    const Vec3 lo = tri[t][0].cwiseMin(tri[t][1]).cwiseMin(tri[t][2]);
    const Vec3 hi = tri[t][0].cwiseMax(tri[t][1]).cwiseMax(tri[t][2]);
    for (long long k = cellOf(lo.z()); k <= cellOf(hi.z()); ++k)
      for (long long j = cellOf(lo.y()); j <= cellOf(hi.y()); ++j)
        for (long long i = cellOf(lo.x()); i <= cellOf(hi.x()); ++i)
          grid[(i * 1000003LL + j) * 1000033LL + k].push_back(static_cast<std::uint32_t>(t));
  }
  std::unordered_set<std::uint64_t> tested;
  for (const auto& [key, list] : grid)
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b) {
        const std::uint32_t s = std::min(list[a], list[b]), t = std::max(list[a], list[b]);
        bool shared = false;
        for (vtkIdType u : ids[s])
          for (vtkIdType v : ids[t]) shared = shared || u == v;
        if (shared || !tested.insert((static_cast<std::uint64_t>(s) << 32) | t).second) continue;
        if (!trianglesCross(tri[s], tri[t])) continue;
        if (result.count++ == 0) result.first = s, result.second = t;
        if (result.count >= limit) return result;
      }
  return result;
}

}  // namespace sph
