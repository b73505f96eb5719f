#pragma once
// An axis-aligned box: `min (x y z); max (x y z);` and, for container walls, `open (zMax);`
// listing faces without wall (xMin xMax yMin yMax zMin zMax).
#include "geometry/Shape.hpp"

namespace sph {

class BoxShape : public Shape {
 public:
  BoxShape(const Dictionary& d, const LatticeContext& ctx);
  bool inside(const Vec3& p) const override;
  FittedPoints fluidPoints(const FluidFit& fit) const override;
  std::vector<Vec3> containerWallPoints() const override;
  std::vector<Vec3> solidBodyPoints() const override;
  double boundaryVolumeFactor() const override { return ctx_.wallLayout.layerSpacing; }
  std::pair<Vec3, Vec3> bounds() const override { return {min_, max_}; }
  // Outside (container walls): to the nearest point of the box (an edge or corner diagonally).
  // Inside (a solid body): to each face along its axis, nearest first.
  std::vector<Vec3> toWallCandidates(const Vec3& p) const override;

 private:
  Vec3 fluidMax(double level) const;  // max_, its z lowered to a level below it

  Vec3 min_, max_;
  LatticeContext ctx_;
};

}  // namespace sph
