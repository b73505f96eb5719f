#pragma once
// A sphere (a circle in 2D, in the x–z plane): `centre (x y z); radius r;`.
#include "geometry/ImplicitShape.hpp"

namespace sph {

class SphereShape : public ImplicitShape {
 public:
  SphereShape(const Dictionary& d, const LatticeContext& ctx);
  double signedDistance(const Vec3& p) const override { return (p - centre_).norm() - radius_; }
  Vec3 gradient(const Vec3& p) const override;

 private:
  Vec3 centre_;
  double radius_;
};

}  // namespace sph
