#include "geometry/ImplicitShape.hpp"

#include <cmath>
#include <unordered_map>

#include "geometry/LatticeLoop.hpp"

namespace sph {

WallLayout readWallLayout(const Dictionary& d, WallLayout w) {
  w.layers = static_cast<int>(d.getLabelOr("layers", w.layers));
  w.layerSpacing = d.getScalarOr("layerSpacing", w.layerSpacing);
  w.stagger = d.getBoolOr("stagger", w.stagger);
  if (w.layers < 1) d.error("layers", "expected at least 1 boundary layer");
  if (!(w.layerSpacing > 0)) d.error("layerSpacing", "expected a positive spacing (in units of dx)");
  return w;
}

ImplicitShape::ImplicitShape(const Dictionary& d, const LatticeContext& ctx) : ctx_(ctx) {
  ctx_.wallLayout = readWallLayout(d, ctx.wallLayout);
}

void ImplicitShape::setBounds(const Vec3& lo, const Vec3& hi) {
  lo_ = lo, hi_ = hi;
  if (ctx_.dimension == 2) lo_.y() = hi_.y() = 0;
}

bool ImplicitShape::inBounds(const Vec3& p) const {
  for (int a = 0; a < 3; ++a) {
    if (ctx_.dimension == 2 && a == 1) continue;
    if (p[a] < lo_[a] || p[a] > hi_[a]) return false;
  }
  return true;
}

bool ImplicitShape::inside(const Vec3& p) const {
  // A point on the surface (a lattice-aligned slope, a face at a multiple of dx) is judged a
  // little off it, along a fixed direction mostly along +x: of the two faces of a slab it is
  // inside one and outside the other, so such rows count as the half cells they are.
  const Vec3 q = p + 1e-6 * ctx_.dx * Vec3(1, ctx_.dimension == 2 ? 0.0 : 0.618034, 0.381966);
  return inBounds(q) && signedDistance(q) < 0;
}

Vec3 ImplicitShape::gradient(const Vec3& p) const {
  const double e = 1e-4 * ctx_.dx;
  Vec3 g = Vec3::Zero();
  for (int a = 0; a < 3; ++a) {
    if (ctx_.dimension == 2 && a == 1) continue;
    Vec3 q = p, r = p;
    q[a] += e, r[a] -= e;
    g[a] = (signedDistance(q) - signedDistance(r)) / (2 * e);
  }
  const double n = g.norm();
  return n > 0 ? Vec3(g / n) : g;
}

std::vector<Vec3> ImplicitShape::fluidPoints() const {
  std::vector<Vec3> pts;
  forLatticePoints(lo_, hi_, ctx_.dx, ctx_.dimension, 0.0, [&](const Vec3& p) {
    if (inside(p)) pts.push_back(p);
  });
  return pts;
}

namespace {
const double mergeRadius = 0.5;   // in dx: closer points of one layer are merged
const int relaxSteps = 12;        // smoothing steps of each layer's cover
const double relaxRadius = 1.05;  // in dx: neighbours closer than this push apart
}  // namespace

bool ImplicitShape::project(Vec3& p, double d) const {
  const bool plane = ctx_.dimension == 2;
  Vec3 g;
  double err = distanceAndGradient(p, g) - d;
  for (int it = 0; it < 6 && std::abs(err) > 1e-9 * ctx_.dx; ++it) {
    if (plane) g.y() = 0;
    if (!(g.norm() > 0.5)) return false;
    p -= err * g / g.norm();
    if (plane) p.y() = 0;
    err = distanceAndGradient(p, g) - d;
  }
  return std::abs(err) <= 1e-3 * ctx_.dx;  // false on a ridge of the distance
}

void ImplicitShape::relax(std::vector<Vec3>& layer, double d) const {
  // Particles closer than dx push each other apart along the surface (Jacobi steps), then
  // return onto the offset surface: an even cover where the lattice's projection is uneven.
  const double dx = ctx_.dx, r0 = relaxRadius * dx;
  auto cell = [&](double v) { return static_cast<long>(std::floor(v / r0)); };
  auto key = [](long i, long j, long l) { return (i * 1000003LL + j) * 1000033LL + l; };
  for (int step = 0; step < relaxSteps; ++step) {
    std::unordered_map<long long, std::vector<std::size_t>> cells;
    for (std::size_t i = 0; i < layer.size(); ++i)
      cells[key(cell(layer[i].x()), cell(layer[i].y()), cell(layer[i].z()))].push_back(i);
    std::vector<Vec3> moved = layer;
    for (std::size_t i = 0; i < layer.size(); ++i) {
      Vec3 disp = Vec3::Zero();
      const long a0 = cell(layer[i].x()), b0 = cell(layer[i].y()), c0 = cell(layer[i].z());
      for (long a = a0 - 1; a <= a0 + 1; ++a)
        for (long b = b0 - 1; b <= b0 + 1; ++b)
          for (long c = c0 - 1; c <= c0 + 1; ++c) {
            auto it = cells.find(key(a, b, c));
            if (it == cells.end()) continue;
            for (std::size_t j : it->second) {
              const Vec3 v = layer[i] - layer[j];
              const double r = v.norm();
              if (j != i && r < r0 && r > 0) disp += 0.25 * (r0 - r) * v / r;
            }
          }
      Vec3 q = layer[i] + disp;
      if (project(q, d) && (!clippedByBounds() || inBounds(q))) moved[i] = q;
    }
    layer.swap(moved);
  }
}

std::vector<Vec3> ImplicitShape::offsetLayers(double side) const {
  const double dx = ctx_.dx;
  const WallLayout& w = ctx_.wallLayout;
  std::vector<Vec3> pts;
  for (int k = 0; k < w.layers; ++k) {
    const double d = side * (0.5 + k * w.layerSpacing) * dx;  // this layer's signed distance
    const double shift = (w.stagger && k % 2 == 1) ? dx / 2 : 0.0;
    Vec3 lo = lo_, hi = hi_;
    if (side > 0 && !clippedByBounds()) lo.array() -= std::abs(d) + dx, hi.array() += std::abs(d) + dx;
    // Points of this layer hashed by cell (size dx) to merge those closer than dx/2.
    std::unordered_map<long long, std::vector<std::size_t>> cells;
    std::vector<Vec3> layer;
    auto key = [&](long i, long j, long l) { return (i * 1000003LL + j) * 1000033LL + l; };
    auto cell = [&](double v) { return static_cast<long>(std::floor(v / dx)); };
    auto addMerged = [&](const Vec3& p) {
      const long i = cell(p.x()), j = cell(p.y()), l = cell(p.z());
      for (long a = i - 1; a <= i + 1; ++a)
        for (long b = j - 1; b <= j + 1; ++b)
          for (long c = l - 1; c <= l + 1; ++c) {
            auto it = cells.find(key(a, b, c));
            if (it == cells.end()) continue;
            for (std::size_t idx : it->second)
              if ((layer[idx] - p).norm() < mergeRadius * dx) return;
          }
      cells[key(i, j, l)].push_back(layer.size());
      layer.push_back(p);
    };
    forLatticePoints(lo, hi, dx, ctx_.dimension, shift, [&](const Vec3& q) {
      const double f = signedDistanceNear(q, std::abs(d) + dx);
      if (!(f - d >= -dx / 2 && f - d < dx / 2)) return;
      // Project onto the offset surface (Newton steps along the distance gradient).
      Vec3 p = q;
      if (!project(p, d) || (clippedByBounds() && !inBounds(p))) return;
      addMerged(p);
    });
    relax(layer, d);
    pts.insert(pts.end(), layer.begin(), layer.end());
  }
  return pts;
}

}  // namespace sph
