#include "geometry/halfSpace/HalfSpaceShape.hpp"

namespace sph {

SPH_REGISTER(Shape, HalfSpaceShape, "halfSpace");

HalfSpaceShape::HalfSpaceShape(const Dictionary& d, const LatticeContext& ctx) : ImplicitShape(d, ctx) {
  point_ = d.getVector("point");
  normal_ = d.getVector("normal");
  if (ctx.dimension == 2) normal_.y() = 0, point_.y() = 0;
  if (!(normal_.norm() > 0)) d.error("normal", "expected a non-zero normal (in the x–z plane in 2D)");
  normal_.normalize();
  const Vec3 lo = d.getVector("min"), hi = d.getVector("max");
  for (int a = 0; a < 3; ++a) {
    if (ctx.dimension == 2 && a == 1) continue;
    if (!(hi[a] > lo[a])) d.error("max", "expected max > min in every direction");
  }
  setBounds(lo, hi);
}

}  // namespace sph
