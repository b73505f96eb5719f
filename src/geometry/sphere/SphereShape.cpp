#include "geometry/sphere/SphereShape.hpp"

namespace sph {

SPH_REGISTER(Shape, SphereShape, "sphere");

SphereShape::SphereShape(const Dictionary& d, const LatticeContext& ctx) : ImplicitShape(d, ctx) {
  centre_ = d.getVector("centre");
  radius_ = d.getScalar("radius");
  if (!(radius_ > 0)) d.error("radius", "expected a positive radius");
  if (ctx.dimension == 2) centre_.y() = 0;
  setBounds(centre_ - Vec3::Constant(radius_), centre_ + Vec3::Constant(radius_));
}

Vec3 SphereShape::gradient(const Vec3& p) const {
  const Vec3 r = p - centre_;
  const double n = r.norm();
  return n > 0 ? Vec3(r / n) : Vec3(0, 0, 1);
}

}  // namespace sph
