#include "geometry/CaseBuilder.hpp"

#include <cmath>
#include <unordered_map>

#include "geometry/Hydrostatics.hpp"
#include "geometry/Shape.hpp"

namespace sph {

namespace {

const std::vector<std::string> roles = {"fluid", "wall", "structure", "cut"};

// Points of earlier entries, hashed by cell of size dx, so a later entry replaces what it
// overlaps (closer than dx/2) and `cut` removes what lies inside its shape.
class PointSet {
 public:
  explicit PointSet(double dx) : dx_(dx) {}
  struct Item {
    Vec3 p;
    int entry;
    bool alive;
  };
  std::vector<Item> items;

  void add(const Vec3& p, int entry) {
    removeNear(p, 0.5 * dx_ * (1 - 1e-9));
    cells_[key(p)].push_back(items.size());
    items.push_back({p, entry, true});
  }
  // Kills the points that `victim` selects lying closer than r (< dx) to a point `near`
  // selects; returns how many.
  template <class Victim, class Near>
  std::size_t removeCloseTo(const Victim& victim, const Near& near, double r) {
    std::size_t n = 0;
    for (auto& it : items) {
      if (!it.alive || !victim(it)) continue;
      const long long i = cellIndex(it.p.x()), j = cellIndex(it.p.y()), k = cellIndex(it.p.z());
      bool close = false;
      for (long long a = i - 1; a <= i + 1 && !close; ++a)
        for (long long b = j - 1; b <= j + 1 && !close; ++b)
          for (long long c = k - 1; c <= k + 1 && !close; ++c) {
            auto cell = cells_.find((a * 1000003LL + b) * 1000033LL + c);
            if (cell == cells_.end()) continue;
            for (std::size_t idx : cell->second)
              if (items[idx].alive && near(items[idx]) && (items[idx].p - it.p).norm() < r) close = true;
          }
      if (close) {
        it.alive = false;
        ++n;
      }
    }
    return n;
  }
  template <class Inside>
  void removeInside(const Inside& inside) {
    for (auto& it : items)
      if (it.alive && inside(it.p)) it.alive = false;
  }

 private:
  long long key(const Vec3& p) const {
    const long long i = std::llround(std::floor(p.x() / dx_)), j = std::llround(std::floor(p.y() / dx_)),
                    k = std::llround(std::floor(p.z() / dx_));
    return (i * 1000003LL + j) * 1000033LL + k;
  }
  void removeNear(const Vec3& p, double r) {
    const long long i = std::llround(std::floor(p.x() / dx_)), j = std::llround(std::floor(p.y() / dx_)),
                    k = std::llround(std::floor(p.z() / dx_));
    for (long long a = i - 1; a <= i + 1; ++a)
      for (long long b = j - 1; b <= j + 1; ++b)
        for (long long c = k - 1; c <= k + 1; ++c) {
          auto it = cells_.find((a * 1000003LL + b) * 1000033LL + c);
          if (it == cells_.end()) continue;
          for (std::size_t idx : it->second)
            if (items[idx].alive && (items[idx].p - p).norm() < r) items[idx].alive = false;
        }
  }
  long long cellIndex(double v) const { return std::llround(std::floor(v / dx_)); }
  double dx_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace

void domainBox(const Dictionary* setupDict, const ParticleStore& ps, Vec3& min, Vec3& max) {
  if (setupDict && setupDict->isDict("domain")) {
    const Dictionary& d = setupDict->subDict("domain");
    min = d.getVector("min");
    max = d.getVector("max");
    return;
  }
  min = Vec3::Constant(1e300), max = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3 p(ps.x[i], ps.y[i], ps.z[i]);
    min = min.cwiseMin(p), max = max.cwiseMax(p);
  }
  const Vec3 ext = max - min;
  min -= 0.1 * ext, max += 0.1 * ext;
  max.z() += ext.z();
}

CaseBuildResult buildCase(const Dictionary& setup, const Dictionary& sphProperties,
                          const PhysicalProperties& phys) {
  CaseBuildResult r;
  LatticeContext ctx;
  ctx.dx = setup.getScalar("dx");
  if (!(ctx.dx > 0)) setup.error("dx", "expected a positive particle spacing");
  ctx.dimension = static_cast<int>(setup.getLabel("dimension"));
  if (ctx.dimension != 2 && ctx.dimension != 3) setup.error("dimension", "expected 2 or 3");
  if (setup.found("depth")) (void)setup.getScalar("depth");  // the conventional macro: not "unused"
  if (const Dictionary* wl = setup.subDictPtr("wallLayout")) {
    ctx.wallLayout.layers = static_cast<int>(wl->getLabelOr("layers", ctx.wallLayout.layers));
    ctx.wallLayout.layerSpacing = wl->getScalarOr("layerSpacing", ctx.wallLayout.layerSpacing);
    ctx.wallLayout.stagger = wl->getBoolOr("stagger", ctx.wallLayout.stagger);
  }

  const Dictionary& geometry = setup.subDict("geometry");
  PointSet set(ctx.dx);
  std::vector<std::string> entryRoles;
  std::vector<double> volumeFactor;  // per entry, boundary particles' volume in dx^dim
  std::vector<std::string> names = geometry.keys();
  for (std::size_t e = 0; e < names.size(); ++e) {
    const Dictionary& d = geometry.subDict(names[e]);
    const std::string role = d.getChoice("role", roles);
    auto shape = Shape::create(d, ctx);
    entryRoles.push_back(role);
    volumeFactor.push_back(role == "fluid" ? 1.0 : shape->boundaryVolumeFactor());
    if (role == "cut") {
      set.removeInside([&](const Vec3& p) { return shape->inside(p); });
      continue;
    }
    const auto pts = role == "fluid"  ? shape->fluidPoints()
                     : role == "wall" ? shape->containerWallPoints()
                                      : shape->solidBodyPoints();
    if (pts.empty())
      d.error("role", "the entry '" + names[e] + "' makes no particles at dx = " + std::to_string(ctx.dx));
    if (role == "structure")  // fluid of earlier entries inside a structure is removed
      set.removeInside([&](const Vec3& p) { return shape->inside(p); });
    for (const auto& p : pts) set.add(p, static_cast<int>(e));
  }

  // Fluid too close to a boundary particle (a box side that is not a whole number of dx leaves
  // the last fluid layer nearer the wall than the lattice's dx) is dropped: closer than
  // minWallDistance·dx (default 0.75; on the lattice the nearest wall particle is dx away).
  const double minWall = setup.getScalarOr("minWallDistance", 0.75);
  if (!(minWall >= 0 && minWall < 1)) setup.error("minWallDistance", "expected a fraction of dx in [0, 1)");
  const auto isFluid = [&](const PointSet::Item& it) {
    return entryRoles[static_cast<std::size_t>(it.entry)] == "fluid";
  };
  r.droppedNearWalls = set.removeCloseTo(
      isFluid, [&](const PointSet::Item& it) { return !isFluid(it); }, minWall * ctx.dx);

  // Hydrostatic density from the local fluid column (formulas.md (e)).
  std::vector<Vec3> fluid;
  for (const auto& it : set.items)
    if (it.alive && entryRoles[static_cast<std::size_t>(it.entry)] == "fluid") fluid.push_back(it.p);
  if (fluid.empty()) setup.error("geometry", "no entry makes fluid particles");
  ColumnTops tops(fluid, ctx.dx, ctx.dimension);
  r.Hmax = tops.maxColumnHeight();
  const SoundSpeed snd = SoundSpeed::read(sphProperties, phys, r.Hmax);
  r.c0 = snd.c0;
  r.h = sphProperties.getScalarOr("hCoef", 1.5) * ctx.dx;
  TaitParameters tait{phys.rho0, snd.c0, snd.gamma, phys.g.norm()};

  ParticleStore& ps = r.particles;
  ps.dimension = ctx.dimension;
  ps.dx = ctx.dx;
  ps.h = r.h;
  for (const auto& n : names) ps.groupIndex(n);
  r.groups.resize(names.size());
  for (std::size_t e = 0; e < names.size(); ++e) r.groups[e] = {names[e], entryRoles[e], 0};
  const double mass = phys.rho0 * std::pow(ctx.dx, ctx.dimension);
  std::uint64_t nextId = 0;
  for (const auto& it : set.items) {
    if (!it.alive) continue;
    const std::string& role = entryRoles[static_cast<std::size_t>(it.entry)];
    const ParticleType type = role == "fluid"  ? ParticleType::fluid
                              : role == "wall" ? ParticleType::wall
                                               : ParticleType::structure;
    const double level = tops.levelAbove(it.p, type == ParticleType::fluid ? 0.0 : r.h * 2);
    const double rho = std::isnan(level) ? phys.rho0 : hydrostaticDensity(tait, level - it.p.z());
    const double p = tait.B() * (std::pow(rho / phys.rho0, tait.gamma) - 1);
    const double m = mass * volumeFactor[static_cast<std::size_t>(it.entry)];
    ps.push_back(it.p.x(), it.p.y(), it.p.z(), 0, 0, 0, rho, p, m, nextId++, type,
                 static_cast<std::uint16_t>(it.entry));
    r.groups[static_cast<std::size_t>(it.entry)].count++;
  }
  domainBox(&setup, ps, r.domainMin, r.domainMax);
  return r;
}

}  // namespace sph
