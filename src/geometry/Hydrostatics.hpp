#pragma once
// Hydrostatic initial state: the Tait-consistent density below a free surface
// (formulas.md (e)): rho(z) = rho0 [1 + rho0 g (level - z)/B]^(1/gamma), B = c0² rho0 / gamma.
#include <vector>

#include "core/Types.hpp"

namespace sph {

struct TaitParameters {
  double rho0 = 1000, c0 = 0, gamma = 7, g = 9.81;
  double B() const { return c0 * c0 * rho0 / gamma; }
};

double hydrostaticDensity(const TaitParameters& tait, double depthBelowSurface);

// Free-surface level above each point, from a set of fluid points: the top of the fluid
// (highest fluid point + dx/2) among the columns within `radius` horizontally; points with no
// fluid above get no level (NaN).
class ColumnTops {
 public:
  ColumnTops(const std::vector<Vec3>& fluid, double dx, int dimension);
  double levelAbove(const Vec3& p, double radius) const;  // NaN when no fluid column is near
  double maxColumnHeight() const { return maxHeight_; }   // highest column top − its bottom

 private:
  double dx_;
  int dimension_;
  long i0_ = 0, j0_ = 0, ni_ = 0, nj_ = 0;
  std::vector<double> top_, bottom_;
  double maxHeight_ = 0;
};

}  // namespace sph
