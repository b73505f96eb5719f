#include "geometry/box/BoxShape.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

SPH_REGISTER(Shape, BoxShape, "box");

namespace {
const std::vector<std::string> faceNames = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

// Reads a layout override from an entry (layers, layerSpacing, stagger, open).
WallLayout readLayout(const Dictionary& d, WallLayout w) {
  w.layers = static_cast<int>(d.getLabelOr("layers", w.layers));
  w.layerSpacing = d.getScalarOr("layerSpacing", w.layerSpacing);
  w.stagger = d.getBoolOr("stagger", w.stagger);
  if (w.layers < 1) d.error("layers", "expected at least 1 boundary layer");
  if (!(w.layerSpacing > 0)) d.error("layerSpacing", "expected a positive spacing (in units of dx)");
  if (d.found("open")) {
    for (const auto& f : d.getWordList("open")) {
      auto it = std::find(faceNames.begin(), faceNames.end(), f);
      if (it == faceNames.end()) d.error("open", "Unknown face '" + f + "'; valid: " + joinNames(faceNames));
      w.open[static_cast<std::size_t>(it - faceNames.begin())] = true;
    }
  }
  return w;
}
}  // namespace

BoxShape::BoxShape(const Dictionary& d, const LatticeContext& ctx) : ctx_(ctx) {
  min_ = d.getVector("min");
  max_ = d.getVector("max");
  for (int a = 0; a < 3; ++a) {
    if (ctx.dimension == 2 && a == 1) continue;
    if (!(max_[a] > min_[a])) d.error("max", "expected max > min in every direction");
  }
  if (ctx.dimension == 2) min_.y() = max_.y() = 0;
  ctx_.wallLayout = readLayout(d, ctx.wallLayout);
}

Vec3 BoxShape::fluidMax(double level) const {
  Vec3 m = max_;
  if (level > min_.z()) m.z() = std::min(max_.z(), level);  // false for NaN (no level)
  return m;
}

bool BoxShape::inside(const Vec3& p) const {
  for (int a = 0; a < 3; ++a) {
    if (ctx_.dimension == 2 && a == 1) continue;
    if (p[a] < min_[a] || p[a] > max_[a]) return false;
  }
  return true;
}

FittedPoints BoxShape::fluidPoints(const FluidFit& fit) const {
  // Fitted to the box below the level and to the planes; a level at or below the bottom leaves
  // no fluid.
  if (fit.level <= min_.z()) return {};
  return fillBoxLattice(min_, fluidMax(fit.level), ctx_.dx, ctx_.dimension, fit.planes);
}

std::vector<Vec3> BoxShape::toWallCandidates(const Vec3& p) const {
  const int nAxes = 3;
  Vec3 c = p;
  for (int a = 0; a < nAxes; ++a) c[a] = std::clamp(p[a], min_[a], max_[a]);
  if (ctx_.dimension == 2) c.y() = p.y();
  if ((c - p).norm() > 1e-9 * ctx_.dx) return {Vec3(c - p)};
  std::vector<Vec3> v;
  for (int a = 0; a < nAxes; ++a) {
    if (ctx_.dimension == 2 && a == 1) continue;
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    lo[a] = min_[a] - p[a];
    hi[a] = max_[a] - p[a];
    v.push_back(lo);
    v.push_back(hi);
  }
  std::stable_sort(v.begin(), v.end(), [](const Vec3& a, const Vec3& b) { return a.norm() < b.norm(); });
  return v;
}

std::vector<Vec3> BoxShape::containerWallPoints() const {
  return boxWallLattice(min_, max_, ctx_.dx, ctx_.dimension, ctx_.wallLayout);
}

std::vector<Vec3> BoxShape::solidBodyPoints() const {
  // The box's own lattice within `layers` spacings of its surface (Lattice.hpp: fitted to the box).
  return fitBoxLattice(min_, max_, ctx_.dx, ctx_.dimension, ctx_.wallLayout.layers);
}

}  // namespace sph
