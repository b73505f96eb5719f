#pragma once
// A closed surface from constant/geometry/ (STL ascii/binary, OBJ, PLY, VTP):
//   type surface; file "block.stl"; scale 0.001; rotate (0 0 90); translate (1 0 0);
// scale (a number or (sx sy sz)) first, then rotate (degrees about x, then y, then z), then
// translate. Inside by ray parity (flipped normals do not matter); boundary layers on offset
// surfaces as every implicit shape.
#include <memory>

#include "geometry/ImplicitShape.hpp"
#include "geometry/surface/TriangleSurface.hpp"

namespace sph {

class SurfaceShape : public ImplicitShape {
 public:
  SurfaceShape(const Dictionary& d, const LatticeContext& ctx);
  double signedDistance(const Vec3& p) const override;
  double signedDistanceNear(const Vec3& p, double band) const override;
  Vec3 gradient(const Vec3& p) const override;
  double distanceAndGradient(const Vec3& p, Vec3& g) const override;
  bool inside(const Vec3& p) const override { return surface_->inside(p); }
  FittedPoints fluidPoints(const FluidFit& fit) const override;
  std::size_t triangles() const { return surface_->size(); }

 private:
  std::unique_ptr<TriangleSurface> surface_;
};

}  // namespace sph
