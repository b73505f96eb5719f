#include "geometry/surface/TriangleSurface.hpp"

#include <vtkCellArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sph {

namespace {
long long gridKey(long i, long j, long k) { return (i * 1000003LL + j) * 1000033LL + k; }

// Nearest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}
}  // namespace

TriangleSurface::TriangleSurface(vtkSmartPointer<vtkPolyData> surface, double cellSize)
    : surface_(surface), cell_(cellSize) {
  lo_ = Vec3::Constant(1e300), hi_ = Vec3::Constant(-1e300);
  const vtkIdType n = surface->GetNumberOfPolys();
  tri_.reserve(static_cast<std::size_t>(n));
  for (vtkIdType c = 0; c < n; ++c) {
    vtkIdType npts;
    const vtkIdType* ids;
    surface->GetCellPoints(c, npts, ids);
    std::array<Vec3, 3> t;
    for (int k = 0; k < 3; ++k) {
      double q[3];
      surface->GetPoint(ids[k], q);
      t[k] = Vec3(q[0], q[1], q[2]);
      lo_ = lo_.cwiseMin(t[k]), hi_ = hi_.cwiseMax(t[k]);
    }
    tri_.push_back(t);
  }
  const double L = (hi_ - lo_).norm();
  ex_ = 1.2345678e-7 * L, ey_ = 0.7654321e-7 * L;
  // Bins over x–y: about two triangles' extent each.
  const long nb = std::clamp<long>(std::lround(std::sqrt(static_cast<double>(tri_.size()) / 2)), 1, 1024);
  nx_ = ny_ = nb;
  bx_ = std::max(hi_.x() - lo_.x(), 1e-300) / nx_, by_ = std::max(hi_.y() - lo_.y(), 1e-300) / ny_;
  bins_.assign(static_cast<std::size_t>(nx_ * ny_), {});
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& v : tri_[t])
      x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
    const long i0 = std::clamp<long>(static_cast<long>(std::floor((x0 - lo_.x()) / bx_)), 0, nx_ - 1);
    const long i1 = std::clamp<long>(static_cast<long>(std::floor((x1 - lo_.x()) / bx_)), 0, nx_ - 1);
    const long j0 = std::clamp<long>(static_cast<long>(std::floor((y0 - lo_.y()) / by_)), 0, ny_ - 1);
    const long j1 = std::clamp<long>(static_cast<long>(std::floor((y1 - lo_.y()) / by_)), 0, ny_ - 1);
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i)
        bins_[static_cast<std::size_t>(j * nx_ + i)].push_back(static_cast<std::uint32_t>(t));
  }
  // The 3D grid: each triangle in the cells of its bounding box that its plane passes through
  // (a large oblique facet does not fill its whole box).
  auto cellOf = [&](double v) { return static_cast<long>(std::floor(v / cell_)); };
  const double halfDiagonal = 0.5 * std::sqrt(3.0) * cell_;
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    const auto& [p0, p1, p2] = tri_[t];
    const Vec3 a = p0.cwiseMin(p1).cwiseMin(p2), b = p0.cwiseMax(p1).cwiseMax(p2);
    Vec3 n = (p1 - p0).cross(p2 - p0);
    n = n.norm() > 0 ? Vec3(n.normalized()) : n;
    for (long k = cellOf(a.z()); k <= cellOf(b.z()); ++k)
      for (long j = cellOf(a.y()); j <= cellOf(b.y()); ++j)
        for (long i = cellOf(a.x()); i <= cellOf(b.x()); ++i) {
          const Vec3 centre = cell_ * Vec3(i + 0.5, j + 0.5, k + 0.5);
          if (std::abs((centre - p0).dot(n)) > halfDiagonal) continue;
          grid_[gridKey(i, j, k)].push_back(static_cast<std::uint32_t>(t));
        }
  }
  stamp_.assign(tri_.size(), 0);
  locator_ = vtkSmartPointer<vtkCellLocator>::New();
  locator_->SetDataSet(surface_);
  locator_->BuildLocator();
}

std::vector<double> TriangleSurface::crossings(double x, double y) const {
  std::vector<double> zs;
  x += ex_, y += ey_;
  if (x < lo_.x() || x > hi_.x() || y < lo_.y() || y > hi_.y()) return zs;
  const long i = std::clamp<long>(static_cast<long>(std::floor((x - lo_.x()) / bx_)), 0, nx_ - 1);
  const long j = std::clamp<long>(static_cast<long>(std::floor((y - lo_.y()) / by_)), 0, ny_ - 1);
  for (std::uint32_t t : bins_[static_cast<std::size_t>(j * nx_ + i)]) {
    const auto& [a, b, c] = tri_[t];
    // Barycentric weights of (x, y) in the triangle's projection (edge functions).
    const double wa = (b.x() - x) * (c.y() - y) - (c.x() - x) * (b.y() - y);
    const double wb = (c.x() - x) * (a.y() - y) - (a.x() - x) * (c.y() - y);
    const double wc = (a.x() - x) * (b.y() - y) - (b.x() - x) * (a.y() - y);
    const bool pos = wa >= 0 && wb >= 0 && wc >= 0, neg = wa <= 0 && wb <= 0 && wc <= 0;
    const double w = wa + wb + wc;
    if ((!pos && !neg) || w == 0) continue;  // outside, or a vertical triangle
    zs.push_back((wa * a.z() + wb * b.z() + wc * c.z()) / w);
  }
  std::sort(zs.begin(), zs.end());
  return zs;
}

bool TriangleSurface::inside(const Vec3& p) const {
  if ((p.array() < lo_.array()).any() || (p.array() > hi_.array()).any()) return false;
  const auto zs = crossings(p.x(), p.y());
  const auto above = zs.end() - std::upper_bound(zs.begin(), zs.end(), p.z());
  return above % 2 == 1;
}

bool TriangleSurface::closestWithin(const Vec3& p, double radius, Vec3& closest) const {
  if (++query_ == 0) std::fill(stamp_.begin(), stamp_.end(), 0), query_ = 1;
  auto cellOf = [&](double v) { return static_cast<long>(std::floor(v / cell_)); };
  double best = radius * radius;
  bool found = false;
  for (long k = cellOf(p.z() - radius); k <= cellOf(p.z() + radius); ++k)
    for (long j = cellOf(p.y() - radius); j <= cellOf(p.y() + radius); ++j)
      for (long i = cellOf(p.x() - radius); i <= cellOf(p.x() + radius); ++i) {
        // Cells farther than the best so far cannot hold a nearer point.
        const Vec3 lo(i * cell_, j * cell_, k * cell_);
        const Vec3 gap = (lo - p).cwiseMax(p - lo - Vec3::Constant(cell_)).cwiseMax(0.0);
        if (gap.squaredNorm() > best) continue;
        auto it = grid_.find(gridKey(i, j, k));
        if (it == grid_.end()) continue;
        for (std::uint32_t t : it->second) {
          if (stamp_[t] == query_) continue;
          stamp_[t] = query_;
          const Vec3 c = closestOnTriangle(p, tri_[t][0], tri_[t][1], tri_[t][2]);
          const double d2 = (c - p).squaredNorm();
          if (d2 <= best) best = d2, closest = c, found = true;
        }
      }
  return found;
}

Vec3 TriangleSurface::closest(const Vec3& p) const {
  double x[3] = {p.x(), p.y(), p.z()}, c[3], dist2;
  vtkIdType cellId;
  int subId;
  locator_->FindClosestPoint(x, c, cellId, subId, dist2);
  return Vec3(c[0], c[1], c[2]);
}

}  // namespace sph
