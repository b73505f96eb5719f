#pragma once
// A capped cylinder along any axis: `point1 (x y z); point2 (x y z); radius r;` (the centres
// of its end discs). In 2D its section by the x–z plane (a disc when the axis is along y).
#include "geometry/ImplicitShape.hpp"

namespace sph {

class CylinderShape : public ImplicitShape {
 public:
  CylinderShape(const Dictionary& d, const LatticeContext& ctx);
  double signedDistance(const Vec3& p) const override;
  // Rings about the axis at r = radius + (k + 1/2) dx, round(2 pi r / dx) to a ring, stacked
  // dx apart along the axis on the lattice's planes (i + 1/2) dx, every other ring turned by
  // half a step; beside the side only (the caps keep the lattice). In 2D, with the axis along y,
  // circles in the x-z plane; with any other axis, the offset surfaces' covers.
  FittedPoints fluidLayerPoints(int layers) const override;
  double fluidLayerDistance(const Vec3& p) const override;

 private:
  bool ringsFit() const;  // 3D, or 2D with the axis along y
  Vec3 p1_, axis_;        // axis_: unit vector from point1 to point2
  double length_, radius_;
};

}  // namespace sph
