#include "geometry/polygon/PolygonShape.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

SPH_REGISTER(Shape, PolygonShape, "polygon");

PolygonShape::PolygonShape(const Dictionary& d, const LatticeContext& ctx) : ImplicitShape(d, ctx) {
  const auto pts = d.getVectorList("points");
  if (pts.size() < 3) d.error("points", "expected at least 3 vertices (x 0 z)");
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& p : pts) {
    x_.push_back(p.x()), z_.push_back(p.z());
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  double area2 = 0;
  for (std::size_t i = 0, n = pts.size(); i < n; ++i)
    area2 += x_[i] * z_[(i + 1) % n] - x_[(i + 1) % n] * z_[i];
  if (!(std::abs(area2) > 0)) d.error("points", "the polygon has no area (collinear vertices)");
  if (ctx.dimension == 3) {
    const auto yr = d.getScalarList("yRange");
    if (yr.size() != 2 || !(yr[1] > yr[0]))
      d.error("yRange", "expected (y0 y1) with y1 > y0: the extrusion along y");
    y0_ = yr[0], y1_ = yr[1];
  }
  lo.y() = y0_, hi.y() = y1_;
  setBounds(lo, hi);
}

double PolygonShape::sectionDistance(double x, double z) const {
  // Distance to the nearest edge; sign by the crossing number (inside: odd), so the
  // vertices' orientation does not matter.
  double d2 = 1e300;
  bool in = false;
  const std::size_t n = x_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double ex = x_[i] - x_[j], ez = z_[i] - z_[j];
    const double t = std::clamp(((x - x_[j]) * ex + (z - z_[j]) * ez) / (ex * ex + ez * ez), 0.0, 1.0);
    const double qx = x - x_[j] - t * ex, qz = z - z_[j] - t * ez;
    d2 = std::min(d2, qx * qx + qz * qz);
    if ((z_[i] > z) != (z_[j] > z) && x < x_[j] + (z - z_[j]) * ex / ez) in = !in;
  }
  return in ? -std::sqrt(d2) : std::sqrt(d2);
}

double PolygonShape::signedDistance(const Vec3& p) const {
  const double ds = sectionDistance(p.x(), p.z());
  if (ctx_.dimension == 2) return ds;
  const double da = std::abs(p.y() - (y0_ + y1_) / 2) - (y1_ - y0_) / 2;  // prism: as a capped cylinder
  return std::min(std::max(ds, da), 0.0) + std::hypot(std::max(ds, 0.0), std::max(da, 0.0));
}

}  // namespace sph
