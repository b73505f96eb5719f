#include "geometry/cylinder/CylinderShape.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

SPH_REGISTER(Shape, CylinderShape, "cylinder");

CylinderShape::CylinderShape(const Dictionary& d, const LatticeContext& ctx) : ImplicitShape(d, ctx) {
  p1_ = d.getVector("point1");
  const Vec3 p2 = d.getVector("point2");
  radius_ = d.getScalar("radius");
  if (!(radius_ > 0)) d.error("radius", "expected a positive radius");
  length_ = (p2 - p1_).norm();
  if (!(length_ > 0)) d.error("point2", "expected point2 different from point1 (the axis' end points)");
  axis_ = (p2 - p1_) / length_;
  // Extent of the end discs along each axis: r·sqrt(1 − a_i²).
  Vec3 ext;
  for (int a = 0; a < 3; ++a) ext[a] = radius_ * std::sqrt(std::max(0.0, 1 - axis_[a] * axis_[a]));
  setBounds(p1_.cwiseMin(p2) - ext, p1_.cwiseMax(p2) + ext);
}

double CylinderShape::signedDistance(const Vec3& p) const {
  // Exact distance to a capped cylinder: radial and axial excesses combined.
  const Vec3 r = p - p1_;
  const double t = r.dot(axis_);
  const double dr = (r - t * axis_).norm() - radius_;
  const double da = std::abs(t - length_ / 2) - length_ / 2;
  return std::min(std::max(dr, da), 0.0) + std::hypot(std::max(dr, 0.0), std::max(da, 0.0));
}

}  // namespace sph
