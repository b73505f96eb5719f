#pragma once
// A half-space within a box (a sloping beach, a bed): `point (x y z); normal (x y z);
// min (x y z); max (x y z);`. The inside is the side the normal points away from (the normal
// points out of the solid, into the water); only the part within [min, max] is laid, and the
// box's faces get no layers (only the plane does).
#include "geometry/ImplicitShape.hpp"

namespace sph {

class HalfSpaceShape : public ImplicitShape {
 public:
  HalfSpaceShape(const Dictionary& d, const LatticeContext& ctx);
  double signedDistance(const Vec3& p) const override { return (p - point_).dot(normal_); }
  Vec3 gradient(const Vec3&) const override { return normal_; }

 protected:
  bool clippedByBounds() const override { return true; }

 private:
  Vec3 point_, normal_;
};

}  // namespace sph
