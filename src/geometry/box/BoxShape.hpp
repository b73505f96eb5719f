#pragma once
// An axis-aligned box: `min (x y z); max (x y z);` and, for container walls, `open (zMax);`
// listing faces without wall (xMin xMax yMin yMax zMin zMax).
#include "geometry/Shape.hpp"

namespace sph {

class BoxShape : public Shape {
 public:
  BoxShape(const Dictionary& d, const LatticeContext& ctx);
  bool inside(const Vec3& p) const override;
  std::vector<Vec3> fluidPoints() const override;
  std::vector<Vec3> containerWallPoints() const override;
  std::vector<Vec3> solidBodyPoints() const override;
  double boundaryVolumeFactor() const override { return ctx_.wallLayout.layerSpacing; }
  double fluidVolumeFactor() const override;
  std::pair<Vec3, Vec3> bounds() const override { return {min_, max_}; }

 private:
  Vec3 min_, max_;
  Vec3 fluidMax_;  // max_, its z lowered to a fluid entry's `level` below it (fitted to that)
  LatticeContext ctx_;
};

}  // namespace sph
