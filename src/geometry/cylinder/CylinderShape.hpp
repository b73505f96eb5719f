#pragma once
// A capped cylinder along any axis: `point1 (x y z); point2 (x y z); radius r;` (the centres
// of its end discs). In 2D its section by the x–z plane (a disc when the axis is along y).
#include "geometry/ImplicitShape.hpp"

namespace sph {

class CylinderShape : public ImplicitShape {
 public:
  CylinderShape(const Dictionary& d, const LatticeContext& ctx);
  double signedDistance(const Vec3& p) const override;

 private:
  Vec3 p1_, axis_;  // axis_: unit vector from point1 to point2
  double length_, radius_;
};

}  // namespace sph
