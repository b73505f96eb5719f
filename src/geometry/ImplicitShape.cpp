#include "geometry/ImplicitShape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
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

std::vector<Vec3> ImplicitShape::toWallCandidates(const Vec3& p) const {
  Vec3 g;
  const double d = distanceAndGradient(p, g);
  if (!std::isfinite(d) || !(g.norm() > 0)) return {};
  return {Vec3(-d * g)};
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

FittedPoints ImplicitShape::fluidPoints(const FluidFit& fit) const {
  FittedPoints f;
  forLatticePoints(lo_, hi_, ctx_.dx, ctx_.dimension, 0.0, [&](const Vec3& p) {
    if (inside(p) && !(p.z() >= fit.level)) f.points.push_back(p);  // NaN level: no cut
  });
  f.volume.assign(f.points.size(), 1.0);
  return f;
}

namespace {

// The cover of each layer. Lengths in units of a, the spacing of the hexagonal cover that
// holds one particle per dx² (a = sqrt(2/√3)·dx ≈ 1.075 dx; in 2D a = dx, one per dx).
const double mergeRadius = 0.5;  // in dx: closer points of one layer are merged
const double coverRange = 2.0;   // in a: the range of the repulsion
const double coverGain = 0.8;    // in a: the move per unit of repulsion
const int coverSteps = 25;       // relaxation steps before and after the count is set
const int projectEvery = 4;      // steps between returns onto the offset surface
const double skin = 0.5;         // in a: neighbour lists hold the pairs within range + skin
const double maxStep = 0.2;      // in a: the longest move of one step

// Points sorted into cubic cells, for neighbour queries within the cell size: a dense grid
// over their bounding box (counting sort), or hashed cells where that box is mostly empty.
class CellGrid {
 public:
  CellGrid(const std::vector<Vec3>& p, double size) : p_(p), size_(size) {
    if (p.empty()) return;
    lo_ = hi_ = p[0];
    for (const Vec3& x : p) lo_ = lo_.cwiseMin(x), hi_ = hi_.cwiseMax(x);
    double total = 1;
    for (int a = 0; a < 3; ++a) total *= (n_[a] = static_cast<long>((hi_[a] - lo_[a]) / size) + 1);
    if (total > 8.0 * static_cast<double>(p.size()) + 4096) {  // sparse: hashed cells
      for (std::size_t i = 0; i < p.size(); ++i)
        hashed_[key(cellOf(p[i]))].push_back(static_cast<std::uint32_t>(i));
      return;
    }
    start_.assign(static_cast<std::size_t>(total) + 1, 0);
    std::vector<std::size_t> cellIndex(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) ++start_[(cellIndex[i] = index(cellOf(p[i]))) + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(p.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < p.size(); ++i) items_[fill[cellIndex[i]]++] = static_cast<std::uint32_t>(i);
  }
  template <class F>
  void forNear(const Vec3& x, F&& f) const {  // every point within the cell size of x (and some more)
    if (p_.empty()) return;
    const std::array<long, 3> c = cellOf(x);
    for (long i = c[0] - 1; i <= c[0] + 1; ++i)
      for (long j = c[1] - 1; j <= c[1] + 1; ++j)
        for (long l = c[2] - 1; l <= c[2] + 1; ++l) {
          if (start_.empty()) {
            auto it = hashed_.find(key({i, j, l}));
            if (it != hashed_.end())
              for (std::uint32_t n : it->second) f(n, p_[n]);
            continue;
          }
          if (i < 0 || j < 0 || l < 0 || i >= n_[0] || j >= n_[1] || l >= n_[2]) continue;
          const std::size_t cell = index({i, j, l});
          for (std::size_t k = start_[cell]; k < start_[cell + 1]; ++k) f(items_[k], p_[items_[k]]);
        }
  }

 private:
  std::array<long, 3> cellOf(const Vec3& x) const {
    std::array<long, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = static_cast<long>(std::floor((x[a] - lo_[a]) / size_));
    return c;
  }
  std::size_t index(const std::array<long, 3>& c) const {
    return static_cast<std::size_t>((c[2] * n_[1] + c[1]) * n_[0] + c[0]);
  }
  static long long key(const std::array<long, 3>& c) { return (c[0] * 1000003LL + c[1]) * 1000033LL + c[2]; }
  const std::vector<Vec3>& p_;
  double size_;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
  long n_[3] = {1, 1, 1};
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> items_;
  std::unordered_map<long long, std::vector<std::uint32_t>> hashed_;
};

// The repulsion between two particles q = 2r/range apart: minus the derivative of a
// Wendland C2 function of r (positive definite, so the cover does not cluster).
double repulsion(double q) {
  const double t = 1 - q / 2;
  return q < 2 ? q * t * t * t : 0.0;
}
double potential(double q) {
  const double t = 1 - q / 2;
  return q < 2 ? t * t * t * t * (2 * q + 1) : 0.0;
}

}  // namespace

bool ImplicitShape::project(Vec3& p, double d, Vec3* normal) const {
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
  if (plane) g.y() = 0;
  if (normal) *normal = g.norm() > 0 ? Vec3(g / g.norm()) : g;
  return std::abs(err) <= 1e-3 * ctx_.dx;  // false on a ridge of the distance
}

double ImplicitShape::coverSpacing() const {
  return ctx_.dimension == 2 ? ctx_.dx : ctx_.dx * std::sqrt(2 / std::sqrt(3.0));
}

void ImplicitShape::relax(Cover& c, double d, int steps) const {
  // Jacobi steps of a smooth repulsion along the surface (the normal part of each move is
  // dropped, and one Newton step returns the particle onto the offset surface): particles
  // spread from where the projected lattice crowds them into where it leaves gaps. Frozen
  // particles (lattice layers on faces along the axes) push but do not move.
  const bool plane = ctx_.dimension == 2;
  const double a = coverSpacing(), r0 = coverRange * a, rl = r0 + skin * a;
  const std::size_t n = c.p.size();
  std::vector<std::size_t> start, list;  // neighbour lists (within rl) of the moving particles
  std::vector<Vec3> built;               // positions when the lists were built
  double moved = 1e300;
  std::vector<Vec3> anchor = c.p;  // the last positions on the surface
  for (int step = 0; step < steps; ++step) {
    if (moved > skin * a / 2) {
      const CellGrid cells(c.p, rl);
      start.assign(n + 1, 0);
      list.clear();
      for (std::size_t i = 0; i < n; ++i) {
        start[i] = list.size();
        if (c.frozen[i]) continue;
        cells.forNear(c.p[i], [&](std::size_t j, const Vec3& q) {
          if (j != i && (c.p[i] - q).squaredNorm() < rl * rl) list.push_back(j);
        });
      }
      start[n] = list.size();
      built = c.p;
      moved = 0;
    }
    std::vector<Vec3> next = c.p;
    for (std::size_t i = 0; i < n; ++i) {
      if (c.frozen[i]) continue;
      Vec3 f = Vec3::Zero();
      for (std::size_t k = start[i]; k < start[i + 1]; ++k) {
        const Vec3 v = c.p[i] - c.p[list[k]];
        const double r = v.norm();
        if (r > 0 && r < r0) f += repulsion(2 * r / r0) * v / r;
      }
      Vec3 disp = coverGain * a * (f - f.dot(c.normal[i]) * c.normal[i]);
      if (plane) disp.y() = 0;
      const double len = disp.norm();
      if (len > maxStep * a) disp *= maxStep * a / len;
      Vec3 q = c.p[i] + disp, g;
      if (step % projectEvery != projectEvery - 1 && step != steps - 1) {
        next[i] = q;  // along the tangent plane, close to the surface
        continue;
      }
      // One Newton step back onto the surface; where it fails, the last point on it.
      const double err = distanceAndGradient(q, g) - d;
      if (plane) g.y() = 0;
      next[i] = anchor[i];
      if (!(g.norm() > 0.5) || !(std::abs(err) < 0.25 * ctx_.dx)) continue;
      g /= g.norm();
      q -= err * g;
      if (plane) q.y() = 0;
      if (clippedByBounds() && !inBounds(q)) continue;
      next[i] = anchor[i] = q;
      c.normal[i] = g;
    }
    c.p.swap(next);
    double m = 0;
    for (std::size_t i = 0; i < n; ++i) m = std::max(m, (c.p[i] - built[i]).squaredNorm());
    moved = std::sqrt(m);
  }
}

void ImplicitShape::setCount(Cover& c, std::size_t target, double d) const {
  // Removes the particles of the most crowded spots, or adds particles beside those of the
  // emptiest, a few apart at a time, relaxing in between, until the layer holds `target`.
  const double a = coverSpacing(), r0 = coverRange * a;
  for (int round = 0; round < 20 && c.p.size() != target; ++round) {
    const std::size_t n = c.p.size();
    const CellGrid cells(c.p, r0);
    std::vector<double> rho(n, 0.0);
    std::vector<Vec3> push(n, Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i)
      cells.forNear(c.p[i], [&](std::size_t, const Vec3& q) {
        const Vec3 v = c.p[i] - q;
        const double r = v.norm();
        if (r >= r0) return;
        rho[i] += potential(2 * r / r0);
        if (r > 0) push[i] += repulsion(2 * r / r0) * v / r;
      });
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < n; ++i)
      if (!c.frozen[i]) order.push_back(i);
    const bool remove = n > target;
    std::sort(order.begin(), order.end(),
              [&](std::size_t i, std::size_t j) { return remove ? rho[i] > rho[j] : rho[i] < rho[j]; });
    std::size_t left = remove ? n - target : target - n;
    std::vector<char> blocked(n, 0), gone(n, 0);
    Cover added;
    for (std::size_t i : order) {
      if (left == 0) break;
      if (blocked[i]) continue;
      Vec3 x = c.p[i];
      if (remove) {
        gone[i] = 1;
      } else {
        // Beside i, away from its neighbours (into the gap), half a spacing along the surface.
        Vec3 dir = push[i] - push[i].dot(c.normal[i]) * c.normal[i];
        if (ctx_.dimension == 2) dir.y() = 0;
        if (!(dir.norm() > 1e-6)) continue;
        x += 0.5 * a * dir / dir.norm();
        Vec3 g;
        if (!project(x, d, &g) || (clippedByBounds() && !inBounds(x))) continue;
        added.p.push_back(x), added.normal.push_back(g), added.frozen.push_back(0);
      }
      --left;
      cells.forNear(x, [&](std::size_t j, const Vec3& q) { blocked[j] |= (x - q).norm() < 2 * a; });
    }
    Cover kept;
    for (std::size_t i = 0; i < n; ++i)
      if (!gone[i])
        kept.p.push_back(c.p[i]), kept.normal.push_back(c.normal[i]), kept.frozen.push_back(c.frozen[i]);
    kept.p.insert(kept.p.end(), added.p.begin(), added.p.end());
    kept.normal.insert(kept.normal.end(), added.normal.begin(), added.normal.end());
    kept.frozen.insert(kept.frozen.end(), added.frozen.begin(), added.frozen.end());
    c = std::move(kept);
    relax(c, d, 5);
  }
}

FittedPoints ImplicitShape::fluidLayerPoints(int layers) const {
  WallLayout w = ctx_.wallLayout;  // the layers' stagger, at the lattice's spacing dx
  w.layers = layers, w.layerSpacing = 1.0;
  FittedPoints f;
  f.points = offsetLayers(+1, w);
  f.volume.assign(f.points.size(), 1.0);
  return f;
}

std::vector<Vec3> ImplicitShape::offsetLayers(double side, const WallLayout& w) const {
  const double dx = ctx_.dx, cell = std::pow(dx, ctx_.dimension);
  std::vector<Vec3> pts;
  for (int k = 0; k < w.layers; ++k) {
    const double d = side * (0.5 + k * w.layerSpacing) * dx;  // this layer's signed distance
    const double shift = (w.stagger && k % 2 == 1) ? dx / 2 : 0.0;
    Vec3 lo = lo_, hi = hi_;
    // The lattice around the layer and the band of its area estimate (below), which reaches dx/2
    // out of a solid body's surface for the first layer.
    const double reach = side > 0 ? std::abs(d) + dx : std::max(0.0, dx - std::abs(d));
    if (!clippedByBounds()) lo.array() -= reach, hi.array() += reach;
    // Points hashed by cell (size dx) to merge those closer than mergeRadius: `isolated`
    // tells whether no point of `kept` hashed so far is that close to p.
    std::unordered_map<long long, std::vector<std::size_t>> cells;
    auto key = [&](const Vec3& p, int da, int db, int dc) {
      const auto c = [&](double v) { return static_cast<long long>(std::floor(v / dx)); };
      return ((c(p.x()) + da) * 1000003LL + c(p.y()) + db) * 1000033LL + c(p.z()) + dc;
    };
    auto isolated = [&](const std::vector<Vec3>& kept, const Vec3& p) {
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int c = -1; c <= 1; ++c) {
            auto it = cells.find(key(p, a, b, c));
            if (it == cells.end()) continue;
            for (std::size_t idx : it->second)
              if ((kept[idx] - p).norm() < mergeRadius * dx) return false;
          }
      return true;
    };
    Cover layer;
    // The layer's area (length in 2D): the lattice's cells weighted by a smooth bump of the
    // distance from the offset surface (width 2 dx, unit integral), which averages out the
    // lattice's irregular count of points in a band of a curved surface.
    double area = 0;
    forLatticePoints(lo, hi, dx, ctx_.dimension, shift, [&](const Vec3& q) {
      const double f = signedDistanceNear(q, std::abs(d) + dx);
      if (std::abs(f - d) < dx) area += cell * (1 + std::cos(std::numbers::pi * (f - d) / dx)) / (2 * dx);
      if (!(f - d >= -dx / 2 && f - d < dx / 2)) return;
      // Project onto the offset surface (Newton steps along the distance gradient).
      Vec3 p = q, g;
      if (!project(p, d, &g) || (clippedByBounds() && !inBounds(p))) return;
      // A lattice point on a face along the axes: the box's lattice layer, kept as it is.
      const bool onLattice = std::abs(f - d) < 1e-9 * dx && g.cwiseAbs().maxCoeff() > 1 - 1e-9;
      if (!isolated(layer.p, p)) return;
      cells[key(p, 0, 0, 0)].push_back(layer.p.size());
      layer.p.push_back(p), layer.normal.push_back(g), layer.frozen.push_back(onLattice);
    });
    if (clippedByBounds()) {
      // Near the bounds that cut the surface the projected lattice stays: the cover is relaxed
      // against it, and its particles do not pile up at the cut.
      const double r0 = coverRange * coverSpacing();
      for (std::size_t i = 0; i < layer.p.size(); ++i)
        for (int a = 0; a < 3; ++a)
          if (!(ctx_.dimension == 2 && a == 1) &&
              (layer.p[i][a] - lo_[a] < r0 || hi_[a] - layer.p[i][a] < r0))
            layer.frozen[i] = 1;
    }
    relax(layer, d, coverSteps);
    if (!clippedByBounds()) {
      const auto target = static_cast<std::size_t>(std::lround(area / (cell / dx)));
      if (target > 0 && layer.p.size() != target) {
        setCount(layer, target, d);
        relax(layer, d, coverSteps);
      }
    }
    // The final positions, on the offset surface to round-off; a particle closer than
    // mergeRadius to one kept before it is dropped (a guard: the repulsion keeps them apart).
    std::vector<Vec3> done;
    cells.clear();
    for (Vec3 p : layer.p) {
      if (!project(p, d) || (clippedByBounds() && !inBounds(p)) || !isolated(done, p)) continue;
      cells[key(p, 0, 0, 0)].push_back(done.size());
      done.push_back(p);
    }
    pts.insert(pts.end(), done.begin(), done.end());
  }
  return pts;
}

}  // namespace sph
