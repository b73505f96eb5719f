#pragma once
// A shape given by its signed distance (negative inside): the common machinery of the
// primitives and of imported surfaces. Fluid is the global lattice (i + 1/2)·dx inside the
// shape; boundary particles lie on offset surfaces at (1/2 + k·layerSpacing)·dx outside
// (a container) or inside (a solid body) the surface, k = 0 .. layers−1, as the box's layers
// (the paper's staggered layers, §2.3.1). Each layer: lattice points within dx/2 of its offset
// surface are projected onto it along the distance gradient, odd layers from the lattice
// shifted by dx/2 (staggered), and points closer than dx/2 to another merged; the cover is
// then relaxed by a smooth repulsion along the surface (range ≈ 2 spacings of the hexagonal
// cover of one particle per dx²), on closed surfaces its count set to the layer's area / dx²
// (the area from the lattice, smoothly weighted by the distance) by removing particles where
// they crowd or adding them where they thin out, and relaxed again: an even cover where the
// projected lattice is uneven (surfaces oblique to the axes, curved, with edges). On faces
// along the axes the layers are the box's lattice layers, untouched (the cover relaxes
// against them), as is the projected lattice near the bounds that cut a clipped surface.
#include <utility>

#include "geometry/Shape.hpp"

namespace sph {

class ImplicitShape : public Shape {
 public:
  // Reads the entry's wallLayout overrides (layers, layerSpacing, stagger).
  ImplicitShape(const Dictionary& d, const LatticeContext& ctx);

  virtual double signedDistance(const Vec3& p) const = 0;  // < 0 inside
  // Signed distance where it is below `band` in magnitude; any value of magnitude >= band
  // (or NaN) elsewhere. Surfaces use it to skip the far field cheaply.
  virtual double signedDistanceNear(const Vec3& p, double /*band*/) const { return signedDistance(p); }
  // Unit gradient of the signed distance (the outward normal of the level set through p);
  // by default central differences.
  virtual Vec3 gradient(const Vec3& p) const;
  // Both at once near the surface (surfaces share the nearest-point query).
  virtual double distanceAndGradient(const Vec3& p, Vec3& g) const {
    g = gradient(p);
    return signedDistance(p);
  }

  bool inside(const Vec3& p) const override;
  FittedPoints fluidPoints(const FluidFit& fit) const override;
  std::vector<Vec3> containerWallPoints() const override { return offsetLayers(+1, ctx_.wallLayout); }
  std::vector<Vec3> solidBodyPoints() const override { return offsetLayers(-1, ctx_.wallLayout); }
  // The covers of the offset surfaces (one particle per dx^dim of their area).
  FittedPoints fluidLayerPoints(int layers) const override;
  double fluidLayerDistance(const Vec3& p) const override { return signedDistance(p); }
  double boundaryVolumeFactor() const override { return ctx_.wallLayout.layerSpacing; }
  std::pair<Vec3, Vec3> bounds() const override { return {lo_, hi_}; }
  // The nearest surface point: p - phi(p) grad phi(p).
  std::vector<Vec3> toWallCandidates(const Vec3& p) const override;

 protected:
  void setBounds(const Vec3& lo, const Vec3& hi);
  // Shapes cut by their bounds (a half-space within a box): no layers beyond the bounds.
  virtual bool clippedByBounds() const { return false; }
  bool inBounds(const Vec3& p) const;
  LatticeContext ctx_;

 private:
  // One layer's particles, their normals (unit distance gradients) and whether they stay put
  // (lattice points on faces along the axes, the cut edges of a clipped surface).
  struct Cover {
    std::vector<Vec3> p, normal;
    std::vector<char> frozen;
  };
  std::vector<Vec3> offsetLayers(double side, const WallLayout& w) const;
  // Onto the offset surface at signed distance d; `normal` gets the unit gradient there.
  bool project(Vec3& p, double d, Vec3* normal = nullptr) const;
  double coverSpacing() const;  // of the hexagonal cover of one particle per dx² (dx in 2D)
  void relax(Cover& c, double d, int steps) const;
  void setCount(Cover& c, std::size_t target, double d) const;  // `target` particles, even
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
};

// Reads layers, layerSpacing and stagger from an entry over the defaults `w`.
WallLayout readWallLayout(const Dictionary& d, WallLayout w);

}  // namespace sph
