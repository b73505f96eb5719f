#pragma once
// A polygon in the x–z plane: `points ((x 0 z) (x 0 z) ...);` (y ignored; closed
// automatically; any orientation, convex or not, not self-intersecting). A 2D shape; in 3D
// it is extruded along y over `yRange (y0 y1);` (a breakwater section, a beach profile).
#include <vector>

#include "geometry/ImplicitShape.hpp"

namespace sph {

class PolygonShape : public ImplicitShape {
 public:
  PolygonShape(const Dictionary& d, const LatticeContext& ctx);
  double signedDistance(const Vec3& p) const override;

 private:
  double sectionDistance(double x, double z) const;  // signed, in the x–z plane
  std::vector<double> x_, z_;
  double y0_ = 0, y1_ = 0;
};

}  // namespace sph
