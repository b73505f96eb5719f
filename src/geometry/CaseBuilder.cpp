#include "geometry/CaseBuilder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

#include "boundary/Periodicity.hpp"
#include "geometry/FluidRelaxation.hpp"
#include "geometry/Hydrostatics.hpp"
#include "geometry/PointSet.hpp"
#include "geometry/Shape.hpp"
#include "io/TimeName.hpp"

namespace sph {

namespace {

const std::vector<std::string> roles = {"fluid", "wall", "structure", "cut", "paddle"};

std::string num(double v) { return timeName(v, 10); }  // 0.05, not 0.050000

// Whether p lies deeper than d inside the shape along every axis (in 2D, x and z): a point of a
// body's skin has a neighbour outside within d.
bool deepInside(const Shape& shape, const Vec3& p, double d, int dimension) {
  for (int a = 0; a < 3; ++a) {
    if (dimension == 2 && a == 1) continue;
    for (double sgn : {-1.0, 1.0}) {
      Vec3 q = p;
      q[a] += sgn * d;
      if (!shape.inside(q)) return false;
    }
  }
  return true;
}

// What the builder keeps of each geometry entry.
struct EntryState {
  std::string name, role;
  std::unique_ptr<Shape> shape;
  ParticleType type = ParticleType::fluid;
  double level = std::numeric_limits<double>::quiet_NaN();  // fluid: `level` (free surface)
  bool solid = false;          // boundary layers inside the shape: fluid is never inside it
  bool containerWall = false;  // a wall with fluid inside it: layers outside its faces
  bool box = false;
  int fluidLayers = 0;   // a solid body: fluid laid on its offset surfaces (fitFluidLayers)
  double relaxBand = 0;  // a solid body: fluid within this of it relaxed (relaxBesideBodies) [m]
  int relaxIterations = 0;
};

// Where fluid may be: inside a container, if any, and outside every solid body.
bool fluidMayBe(const std::vector<EntryState>& entries, const Vec3& q) {
  bool anyContainer = false, inContainer = false;
  for (const auto& s : entries) {
    if (s.solid && s.shape->inside(q)) return false;
    if (s.containerWall) anyContainer = true, inContainer = inContainer || s.shape->inside(q);
  }
  return inContainer || !anyContainer;
}

bool isFluidItem(const std::vector<EntryState>& entries, const PointSet::Item& it) {
  return entries[static_cast<std::size_t>(it.entry)].type == ParticleType::fluid;
}

// The lattice fluid within `layers` dx of a curved solid body is replaced by layers at (k + 1/2)
// dx outside its surface (Shape::fluidLayerPoints: rings about a cylinder, else covers): the
// lattice cut by a curved face leaves the fluid 0.75-1.5 dx from the body's outer layer, and in
// still water that ragged gap drives a flow up the face (about 0.1 m/s beside verticalCylinder3D's
// pile, docs/validation.md, session 29). A cover point is kept where it replaces fluid: a
// removed lattice point lies within dx, the point is within the height range of the removed
// points within 2 dx across (so the free surface and the bed stay where they were), inside no solid
// body and no boundary particle is closer than dx/2; it takes that lattice point's group.
std::size_t fitFluidLayers(PointSet& set, const std::vector<EntryState>& entries, const EntryState& body,
                           double dx) {
  const auto isFluid = [&](const PointSet::Item& it) { return isFluidItem(entries, it); };
  const FittedPoints cover = body.shape->fluidLayerPoints(body.fluidLayers);
  if (cover.points.empty()) return 0;
  // The removed lattice points, and the height range of each dx-wide column of them.
  PointSet removed(dx);
  std::unordered_map<long long, std::pair<double, double>> column;
  const auto cell = [&](double v) { return static_cast<long long>(std::floor(v / dx)); };
  const auto key = [](long long i, long long j) { return i * 1000003LL + j; };
  for (auto& it : set.items)
    if (it.alive && isFluid(it) && body.shape->fluidLayerDistance(it.p) < body.fluidLayers * dx) {
      it.alive = false;
      removed.add(it.p, it.entry, it.group, it.volume);
      auto [c, fresh] = column.try_emplace(key(cell(it.p.x()), cell(it.p.y())), it.p.z(), it.p.z());
      if (!fresh)
        c->second.first = std::min(c->second.first, it.p.z()),
        c->second.second = std::max(c->second.second, it.p.z());
    }
  std::size_t added = 0;
  for (std::size_t idx = 0; idx < cover.points.size(); ++idx) {
    const Vec3& p = cover.points[idx];
    const PointSet::Item* nearest = nullptr;
    double best = dx;
    removed.forEachNear(p, dx, [&](const PointSet::Item& q) {
      if (const double d = (q.p - p).norm(); d < best) best = d, nearest = &q;
    });
    if (!nearest) continue;
    double zLo = std::numeric_limits<double>::infinity(), zHi = -zLo;  // over the columns within 2 dx
    for (long long i = cell(p.x()) - 2; i <= cell(p.x()) + 2; ++i)
      for (long long j = cell(p.y()) - 2; j <= cell(p.y()) + 2; ++j)
        if (auto c = column.find(key(i, j)); c != column.end())
          zLo = std::min(zLo, c->second.first), zHi = std::max(zHi, c->second.second);
    const double tol = 1e-9 * dx;
    if (p.z() < zLo - tol || p.z() > zHi + tol) continue;
    bool blocked =
        set.hasNear(p, 0.5 * dx * (1 - 1e-9), [&](const PointSet::Item& it) { return !isFluid(it); });
    for (const auto& o : entries) blocked = blocked || (o.solid && o.shape->inside(p));
    if (blocked) continue;
    set.add(p, nearest->entry, nearest->group, cover.volume[idx]);
    ++added;
  }
  return added;
}

// The fluid within each asking body's band (Shape::fluidLayerDistance) relaxed (FluidRelaxation.hpp)
// among the points within 2h + 2 dx more, each fluid point mirrored in its column's top; the rest,
// and every boundary particle, fixed. Periodic images are not seen: keep the band away from a
// periodic face; nor is a free surface at the side: keep it away from one.
std::optional<CaseBuildResult::Relaxation> relaxBesideBodies(PointSet& set,
                                                             const std::vector<EntryState>& entries,
                                                             const LatticeContext& ctx,
                                                             const std::string& kernel, double h,
                                                             double minWall) {
  int iterations = 0;
  for (const auto& s : entries)
    if (s.relaxBand > 0 && !s.box) iterations = std::max(iterations, s.relaxIterations);
  if (iterations == 0) return std::nullopt;
  const double dx = ctx.dx, reach = 2 * h + 2 * dx;
  std::vector<Vec3> fluid;
  for (const auto& it : set.items)
    if (it.alive && isFluidItem(entries, it)) fluid.push_back(it.p);
  const ColumnTops tops(fluid, dx, ctx.dimension);
  RelaxationPoints pts;
  std::vector<std::size_t> itemOf;
  for (std::size_t k = 0; k < set.items.size(); ++k) {
    const auto& it = set.items[k];
    if (!it.alive) continue;
    double beyond = std::numeric_limits<double>::infinity();  // outside the nearest band, [m]
    for (const auto& s : entries)
      if (s.relaxBand > 0 && !s.box)
        beyond = std::min(beyond, s.shape->fluidLayerDistance(it.p) - s.relaxBand);
    if (!(beyond < reach)) continue;
    const bool isFluid = isFluidItem(entries, it);
    const double level = isFluid ? tops.levelAbove(it.p, 0) : std::nan("");
    const bool moves = isFluid && beyond < 0 && std::isfinite(level);
    pts.p.push_back(it.p);
    pts.surface.push_back(level);
    pts.volume.push_back(it.volume);
    pts.kind.push_back(moves ? 1 : isFluid ? 0 : 2);
    pts.zMax.push_back(moves ? level - 0.5 * dx : it.p.z());
    itemOf.push_back(k);
  }
  RelaxationSettings rs;
  rs.dx = dx, rs.h = h, rs.dimension = ctx.dimension, rs.kernel = kernel, rs.iterations = iterations;
  rs.minWall = minWall * dx;
  rs.allowed = [&](const Vec3& q) { return fluidMayBe(entries, q); };
  const RelaxationResult res = relaxPoints(pts, rs);
  for (std::size_t m = 0; m < itemOf.size(); ++m) set.items[itemOf[m]].p = pts.p[m];
  return CaseBuildResult::Relaxation{res.moved, iterations, res.before, res.after, res.largestDisplacement};
}

std::filesystem::path caseDirOf(const Dictionary& setup) {
  const std::filesystem::path f = setup.file();
  if (f.has_parent_path() && f.parent_path().filename() == "system") return f.parent_path().parent_path();
  return ".";
}

// Plate index along y of each paddle point (plates `width` wide from the shape's yMin).
std::vector<int> plateIndices(const std::vector<Vec3>& pts, double y0, double y1, double width,
                              int& nPlates) {
  nPlates = std::max(1, static_cast<int>(std::ceil((y1 - y0) / width - 1e-9)));
  std::vector<int> idx;
  idx.reserve(pts.size());
  for (const auto& p : pts)
    idx.push_back(std::clamp(static_cast<int>(std::floor((p.y() - y0) / width)), 0, nPlates - 1));
  return idx;
}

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
                          const PhysicalProperties& phys, std::filesystem::path caseDir) {
  CaseBuildResult r;
  LatticeContext ctx;
  ctx.caseDir = caseDir.empty() ? caseDirOf(setup) : caseDir;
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
  const double dx = ctx.dx;

  const Dictionary& geometry = setup.subDict("geometry");
  PointSet set(dx);
  std::vector<EntryState> entries;
  std::vector<int> groupEntry;  // the entry of each group
  const std::vector<std::string> names = geometry.keys();
  for (const auto& name : names) {  // every entry's shape first: fluid is fitted to later bodies too
    const Dictionary& d = geometry.subDict(name);
    EntryState s;
    s.name = name;
    s.role = d.getChoice("role", roles);
    s.shape = Shape::create(d, ctx);
    s.box = d.getWord("type") == "box";
    s.containerWall =
        s.role == "wall" && d.getChoiceOr("wallSide", {"outside", "inside"}, "outside") == "outside";
    s.solid = s.role == "structure" || s.role == "paddle" || (s.role == "wall" && !s.containerWall);
    s.type = s.role == "fluid"    ? ParticleType::fluid
             : s.role == "wall"   ? ParticleType::wall
             : s.role == "paddle" ? ParticleType::paddle
                                  : ParticleType::structure;
    if (s.role == "fluid" && d.found("level")) s.level = d.getScalar("level");
    if (d.found("fluidLayers")) {
      if (!s.solid)
        d.error("fluidLayers",
                "fluid layers follow a solid body (a structure, a paddle, or a wall with wallSide inside)");
      s.fluidLayers = static_cast<int>(d.getLabel("fluidLayers"));
      if (s.fluidLayers < 0 || s.fluidLayers > 6) d.error("fluidLayers", "expected 0 to 6 layers");
    }
    if (d.found("relaxFluid")) {
      if (!s.solid)
        d.error("relaxFluid",
                "the fluid is relaxed beside a solid body (a structure, a paddle, or a wall with wallSide "
                "inside)");
      if (!d.isDict("relaxFluid"))
        d.error("relaxFluid", "expected a dictionary: relaxFluid { band 0.4; iterations 300; }");
      const Dictionary& rd = d.subDict("relaxFluid");
      s.relaxBand = rd.getScalarOr("band", 8 * ctx.dx);
      if (!(s.relaxBand > 0)) rd.error("band", "expected a positive distance from the body's surface [m]");
      s.relaxIterations = static_cast<int>(rd.getLabelOr("iterations", 300));
      if (s.relaxIterations < 1 || s.relaxIterations > 10000) rd.error("iterations", "expected 1 to 10000");
    }
    entries.push_back(std::move(s));
  }
  for (std::size_t e = 0; e < names.size(); ++e) {
    const Dictionary& d = geometry.subDict(names[e]);
    EntryState& s = entries[e];
    const Shape& shape = *s.shape;
    const int entry = static_cast<int>(e);
    if (s.role == "cut") {
      set.removeInside([&](const PointSet::Item& it) { return shape.inside(it.p); });
      groupEntry.push_back(entry);
      continue;
    }
    std::vector<Vec3> pts;
    std::vector<double> volume;
    if (s.role == "fluid") {
      // Fitted to the faces of the solid boxes inside it, as to its own sides (Lattice.hpp).
      FluidFit fit;
      fit.level = s.level;
      const auto [lo, hi] = shape.bounds();
      for (const auto& o : entries) {
        if (!o.solid || !o.box) continue;
        const auto [olo, ohi] = o.shape->bounds();
        bool overlap = true;
        for (int a = 0; a < 3; ++a)
          if (!(ctx.dimension == 2 && a == 1) && (olo[a] >= hi[a] || ohi[a] <= lo[a])) overlap = false;
        if (!overlap) continue;
        for (int a = 0; a < 3; ++a)
          fit.planes[std::size_t(a)].insert(fit.planes[std::size_t(a)].end(), {olo[a], ohi[a]});
      }
      // Fluid below the level, outside every earlier solid body, never on a boundary particle.
      const FittedPoints fp = shape.fluidPoints(fit);
      if (fp.points.empty() && d.found("level") && s.level <= lo.z() + 0.5 * dx)
        d.error("level", "the entry '" + names[e] + "' makes no particles: level " + num(s.level) +
                             " is at or below the bottom of its shape (z = " + num(lo.z()) +
                             ") at dx = " + num(dx));
      for (std::size_t i = 0; i < fp.points.size(); ++i) {
        const Vec3& p = fp.points[i];
        bool keep = true;
        for (std::size_t q = 0; q < e; ++q)
          if (entries[q].solid && entries[q].shape->inside(p)) keep = false;
        if (keep && set.hasNear(p, 0.5 * dx * (1 - 1e-9), [&](const PointSet::Item& it) {
              return entries[static_cast<std::size_t>(it.entry)].type != ParticleType::fluid;
            }))
          keep = false;
        if (keep) pts.push_back(p), volume.push_back(fp.volume[i]);
      }
    } else {
      pts = s.containerWall ? shape.containerWallPoints() : shape.solidBodyPoints();
      volume.assign(pts.size(), shape.boundaryVolumeFactor());
    }
    if (pts.empty()) d.error("role", "the entry '" + names[e] + "' makes no particles at dx = " + num(dx));
    if (s.solid && s.box) {
      // A solid box thinner than its boundary layers leaves the fluid beside it short of support
      // (a one-column paddle: docs/geometry.md).
      const auto [lo, hi] = shape.bounds();
      const long layers = d.getLabelOr("layers", ctx.wallLayout.layers);
      const std::array<long, 3> counts = fitBoxCounts(lo, hi, dx, ctx.dimension);
      for (int a = 0; a < 3; ++a) {
        if (ctx.dimension == 2 && a == 1) continue;
        const long n = counts[std::size_t(a)];
        if (n < layers)
          r.warnings.push_back(
              "geometry entry '" + names[e] + "' (" + s.role + "): the box is " + std::to_string(n) +
              " particle(s) thick along " + "xyz"[a] + ", fewer than its " + std::to_string(layers) +
              " boundary layers: the fluid beside it lacks the kernel's support (docs/geometry.md)");
      }
    }
    // What earlier entries put inside a solid body is removed, except the boundary particles of
    // its skin (within dx/2 of its surface), which go only if closer than dx/4 to one of the
    // body's particles: a bed that the body goes through keeps its lattice up to the body's
    // outer layer, so no hole wider than the lattice's opens at the seam (docs/geometry.md).
    const auto isBoundary = [&](const PointSet::Item& it) {
      return entries[static_cast<std::size_t>(it.entry)].type != ParticleType::fluid;
    };
    if (s.solid)
      set.removeInside([&](const PointSet::Item& it) {
        return shape.inside(it.p) &&
               (!isBoundary(it) || deepInside(shape, it.p, 0.5 * dx * (1 - 1e-6), ctx.dimension));
      });
    const auto skin = [&](const PointSet::Item& it) {
      return s.solid && it.entry != entry && isBoundary(it) && shape.inside(it.p);
    };
    std::vector<int> plate(pts.size(), 0);
    int nPlates = 1;
    const double width = s.role == "paddle" ? d.getScalarOr("plateWidth", 5 * dx) : 1.0;
    if (!(width > 0)) d.error("plateWidth", "expected a positive plate width [m]");
    if (s.role == "paddle" && ctx.dimension == 3) {  // push plates 5 dx wide in y (§2.3.2)
      const auto [lo, hi] = shape.bounds();
      plate = plateIndices(pts, lo.y(), hi.y(), width, nPlates);
    }
    const int firstGroup = static_cast<int>(groupEntry.size());
    for (int k = 0; k < nPlates; ++k) groupEntry.push_back(entry);
    for (std::size_t i = 0; i < pts.size(); ++i)
      set.add(pts[i], entry, firstGroup + plate[i], volume[i], skin);
  }

  for (const auto& s : entries) {
    if (s.fluidLayers == 0) continue;
    if (s.box)
      r.warnings.push_back("geometry entry '" + s.name +
                           "': fluidLayers has no effect on a box (the fluid's lattice follows its faces)");
    else
      r.fluidLayered.push_back({s.name, s.fluidLayers, fitFluidLayers(set, entries, s, dx)});
  }

  // Fluid too close to a boundary particle (a box side that is not a whole number of dx, a
  // curved wall) is dropped: closer than minWallDistance·dx. By default h/2, where the Wendland
  // C2 pair force peaks (nearer, it weakens as the pair closes), but below dx (the lattice's own
  // spacing from a wall): 0.75 at h = 1.5 dx, 0.95 from 1.9 dx. At h = 2.5 dx fluid laid
  // 0.75-0.95 dx from a cylinder's particles let still water into it (docs/geometry.md).
  const double hCoef = sphProperties.getScalarOr("hCoef", 1.5);
  if (!(hCoef > 0)) sphProperties.error("hCoef", "expected a positive multiple of dx (h = hCoef·dx)");
  const double minWall = setup.getScalarOr("minWallDistance", std::min(0.5 * hCoef, 0.95));
  if (!(minWall >= 0 && minWall < 1)) setup.error("minWallDistance", "expected a fraction of dx in [0, 1)");
  r.minWallDistance = minWall;
  const auto isFluid = [&](const PointSet::Item& it) { return isFluidItem(entries, it); };
  r.droppedNearWalls = set.removeCloseTo(
      isFluid, [&](const PointSet::Item& it) { return !isFluid(it); }, minWall * dx);

  // A relaxed start beside the bodies that ask for one; the point set's cells are stale after it.
  for (const auto& s : entries)
    if (s.relaxBand > 0 && s.box)
      r.warnings.push_back("geometry entry '" + s.name +
                           "': relaxFluid has no effect on a box (the fluid's lattice follows its faces)");
  r.relaxation = relaxBesideBodies(
      set, entries, ctx, sphProperties.getChoiceOr("kernel", {"WendlandC2", "cubicSpline"}, "WendlandC2"),
      hCoef * dx, minWall);

  // Periodic directions (sphProperties' `periodic`, boundary/Periodicity.hpp): positions wrapped
  // into the domain box, the period; a particle that then falls on another (a wall layer laid
  // on both faces) is dropped.
  if (sphProperties.found("periodic")) {
    if (!setup.isDict("domain"))
      setup.error("geometry",
                  "periodic boundaries (constant/sphProperties) need setupDict's "
                  "domain { min; max; }: it is the period");
    const Dictionary& dom = setup.subDict("domain");
    const Periodicity per =
        readPeriodicity(sphProperties, ctx.dimension, dom.getVector("min"), dom.getVector("max"));
    std::set<std::array<long long, 3>> seen;
    for (auto& it : set.items) {
      if (!it.alive) continue;
      per.wrap(it.p.x(), it.p.y(), it.p.z());
      const std::array<long long, 3> key{std::llround(it.p.x() / (1e-3 * dx)),
                                         std::llround(it.p.y() / (1e-3 * dx)),
                                         std::llround(it.p.z() / (1e-3 * dx))};
      if (!seen.insert(key).second) {
        it.alive = false;
        ++r.droppedPeriodic;
      }
    }
  }

  // Hydrostatic density from the local fluid column (formulas.md (e)), or from the entry's
  // level where it gives one.
  std::vector<Vec3> fluid;
  for (const auto& it : set.items)
    if (it.alive && isFluid(it)) fluid.push_back(it.p);
  if (fluid.empty()) setup.error("geometry", "no entry makes fluid particles");
  ColumnTops tops(fluid, dx, ctx.dimension);
  r.Hmax = tops.maxColumnHeight();
  const SoundSpeed snd = SoundSpeed::read(sphProperties, phys, r.Hmax);
  r.c0 = snd.c0;
  r.h = hCoef * dx;
  TaitParameters tait{phys.rho0, snd.c0, snd.gamma, phys.g.norm()};

  ParticleStore& ps = r.particles;
  ps.dimension = ctx.dimension;
  ps.dx = dx;
  ps.h = r.h;
  r.groups.resize(groupEntry.size());
  for (std::size_t g = 0; g < groupEntry.size(); ++g) {
    const EntryState& s = entries[static_cast<std::size_t>(groupEntry[g])];
    const bool plates = s.role == "paddle" && ctx.dimension == 3;
    std::size_t k = 0;
    for (std::size_t q = 0; q < g; ++q) k += groupEntry[q] == groupEntry[g];
    r.groups[g] = {plates ? s.name + "_" + std::to_string(k) : s.name, s.role, 0};
    ps.groupIndex(r.groups[g].name);
  }
  const double mass = phys.rho0 * std::pow(dx, ctx.dimension);
  std::uint64_t nextId = 0;
  // Each boundary particle's vector to its wall's surface (toWallX/Y/Z; fluid: 0), for the
  // ghost-node boundary: the first candidate whose mirror p + 2 v is where fluid may be (inside
  // a container, if any, and outside every solid body); none: 0 (plain DBC there).
  std::vector<real>* toWall[3] = {&ps.addField("toWallX"), &ps.addField("toWallY"), &ps.addField("toWallZ")};
  for (const auto& it : set.items) {
    if (!it.alive) continue;
    const EntryState& s = entries[static_cast<std::size_t>(it.entry)];
    const double level = s.type == ParticleType::fluid && !std::isnan(s.level)
                             ? s.level
                             : tops.levelAbove(it.p, s.type == ParticleType::fluid ? 0.0 : r.h * 2);
    const double rho = std::isnan(level) ? phys.rho0 : hydrostaticDensity(tait, level - it.p.z());
    const double p = tait.B() * (std::pow(rho / phys.rho0, tait.gamma) - 1);
    ps.push_back(it.p.x(), it.p.y(), it.p.z(), 0, 0, 0, rho, p, mass * it.volume, nextId++, s.type,
                 static_cast<std::uint16_t>(it.group));
    if (s.type != ParticleType::fluid)
      for (const Vec3& v : s.shape->toWallCandidates(it.p))
        if (fluidMayBe(entries, it.p + 2 * v)) {
          for (int a = 0; a < 3; ++a) toWall[a]->back() = real(v[a]);
          break;
        }
    r.groups[static_cast<std::size_t>(it.group)].count++;
  }
  domainBox(&setup, ps, r.domainMin, r.domainMax);
  return r;
}

}  // namespace sph
