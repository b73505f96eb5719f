#include "sph/Scheme.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include "core/Error.hpp"
#include "sph/BuiltSchemes.hpp"

namespace sph {

namespace {

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  std::sort(w.begin(), w.end());
  return w;
}

// The error for a combination not built: the built ones a single choice away (one word changed,
// added or removed), one per line, else all of them.
std::string notBuiltMessage(const std::string& name, const std::vector<std::string>& built) {
  const auto want = words(name);
  std::vector<std::string> near;
  for (const auto& b : built) {
    const auto have = words(b);
    std::vector<std::string> diff;
    std::set_symmetric_difference(want.begin(), want.end(), have.begin(), have.end(),
                                  std::back_inserter(diff));
    if (diff.size() <= 2 && !(diff.size() == 2 && have.size() != want.size())) near.push_back(b);
  }
  std::string m =
      "The scheme combination '" + name +
      "' is not built (the dimension comes from the particles; kernel, viscosity, " +
      "densityDiffusion, precision, kernelCorrection, turbulence from constant/sphProperties).\n" +
      (near.empty() ? "Built combinations:" : "Built combinations one choice away:");
  for (const auto& b : near.empty() ? built : near) m += "\n  " + b;
  return m + "\n(" + std::to_string(built.size()) + " built in all; docs/models.md lists the models' sets)";
}

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

const char* typeName(std::uint8_t t) {
  switch (t) {
    case 0:
      return "fluid";
    case 1:
      return "wall";
    case 2:
      return "paddle";
    case 3:
      return "structure";
  }
  return "unknown type";
}
}  // namespace

std::vector<std::string> Scheme::builtCombinations() { return builtForceModelNames(); }

std::unique_ptr<Scheme> Scheme::create(const SchemeSettings& s) {
  s.validate();
  PairParams p;
  p.dim = s.dimension;
  p.h = s.h();
  p.dx = s.dx;
  p.eos = TaitEOS(s.rho0, s.c0, s.gamma);
  p.g = s.gravity;
  if (s.dimension == 2) p.g[1] = 0;
  p.nu0 = s.nu0;
  p.alpha = s.alpha;
  p.delta = s.delta;
  p.beta = s.beta;
  p.modifiedDBC = s.boundary == BoundaryType::modifiedDBC;
  p.wallDensityFromPressure = s.wallDensityFromPressure;
  p.ghostNodeDBC = s.boundary == BoundaryType::ghostNodeDBC;
  p.ghostMinDeterminant = s.ghostMinDeterminant;
  p.skin = 2.0 * p.h * s.neighbourSkin;
  p.cspmMinDeterminant = s.cspmMinDeterminant;
  p.cspmMaxCondition = s.cspmMaxCondition;
  p.cspmContinuity = s.cspmContinuity;
  p.cspmWallMean = s.cspmWallMean;
  p.cspmRegion = s.cspmRegion;
  p.cspmRegionMin = s.cspmRegionMin;
  p.cspmRegionMax = s.cspmRegionMax;
  p.smagorinskyCs = s.smagorinskyCs;
  p.vonKarman = s.vonKarman;
  p.spsCI = s.spsCI;
  p.shifting = s.shifting == ShiftingType::fickian;
  p.shiftingCoefficient = s.shiftingCoefficient;
  p.shiftingFreeSurface = s.shiftingThreshold();
  const std::string name = s.combinationName();
  auto forces = makeForceModel(name, p);
  if (!forces) throw FatalError(notBuiltMessage(name, builtCombinations()));
  auto scheme = std::make_unique<Scheme>(s, std::move(forces));
  scheme->prm_ = p;
  return scheme;
}

Scheme::Scheme(const SchemeSettings& s, std::unique_ptr<ForceModel> forces)
    : settings_(s), forces_(std::move(forces)), integrator_(Integrator::create(s)) {
  prm_.h = s.h();
  prm_.skin = 2.0 * prm_.h * s.neighbourSkin;
  nuMax_ = s.viscosity == ViscosityType::laminar ? s.nu0 : s.alpha * s.h() * s.c0 / (2.0 * (s.dimension + 2));
}

Scheme::~Scheme() = default;

double Scheme::deltaTLimit(const ForceStats& st) const {
  const double h = prm_.h;
  const double a = std::sqrt(st.maxAccel2);
  const double dtf = a > 0 ? std::sqrt(h / a) : std::numeric_limits<double>::infinity();
  const double dtcv = h / (settings_.c0 + h * st.maxMu);
  double dt = settings_.cflNumber * std::min(dtf, dtcv);
  if (nuMax_ + st.maxNuT > 0) dt = std::min(dt, 0.125 * h * h / (nuMax_ + st.maxNuT));  // SPS: + nu_t
  return std::min(dt, settings_.maxDeltaT);
}

void Scheme::eosAll(ParticleStore& ps, bool fluidOnly) {
  const TaitEOS eos = prm_.eos;
  const std::size_t n = ps.size();
  real* p = ps.p.data();
  const real* rho = ps.rho.data();
  const std::uint8_t* type = ps.type.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (!fluidOnly || type[i] == 0) p[i] = real(eos.pressure(rho[i]));
}

double Scheme::maxAll(double v) {
  if (!halo_) return v;
  const auto t0 = Clock::now();
  halo_->maxAll(&v, 1);
  timings_.communication += seconds(t0, Clock::now());
  return v;
}

void Scheme::ensureNeighbours(ParticleStore& ps, double extra, bool stepStart) {
  // Safe while no particle can have moved half the skin since the sort (see CellList.hpp).
  if (!needSort_ && cells_.numParticles() == ps.size() && dispSinceSort_ + extra <= 0.5 * prm_.skin) return;
  if (halo_ && stepStart) {
    // Migration and a new halo plan: only where no integrator scratch is live.
    const auto t0 = Clock::now();
    ps.dropGhosts();
    removeOutside(ps);  // fluid the last step counted outside the domain
    halo_->rebuild(ps, haloWidth());
    timings_.communication += seconds(t0, Clock::now());
  }
  const auto t0 = Clock::now();
  cells_.build(ps, settings_.dimension, 2.0 * prm_.h + prm_.skin);
  cells_.reorder(ps);
  if (halo_) halo_->reorder(cells_.order());
  integrator_->reorder(cells_);
  needSort_ = false;
  dispSinceSort_ = 0;
  ++timings_.sorts;
  timings_.neighbourSearch += seconds(t0, Clock::now());
}

ForceStats Scheme::evaluateForces(ParticleStore& ps, double t) {
  ensureNeighbours(ps, 0.0, true);
  if (halo_) {
    const auto t0 = Clock::now();
    halo_->updateKinematics(ps);
    timings_.communication += seconds(t0, Clock::now());
  }
  const double commBefore = halo_ ? halo_->seconds() : 0;
  const auto t0 = Clock::now();
  Vec3 frame = Vec3::Zero();
  for (ForceTerm* term : terms_) frame += term->frameAcceleration(t);
  forces_->setFrameAcceleration({frame.x(), frame.y(), frame.z()});
  const ForceStats st = forces_->compute(ps, cells_, rates_, halo_);
  for (ForceTerm* term : terms_) term->add(ps, cells_, rates_, t);
  const double comm = halo_ ? halo_->seconds() - commBefore : 0;
  timings_.forces += seconds(t0, Clock::now()) - comm;
  timings_.communication += comm;
  ++timings_.evaluations;
  timings_.correctionFallbacks += st.correctionFallbacks;
  return st;
}

void Scheme::initialise(ParticleStore& ps) {
  const std::size_t n = ps.size();
  for (const auto* v : {&ps.y, &ps.z, &ps.vx, &ps.vy, &ps.vz, &ps.rho, &ps.p, &ps.mass})
    if (v->size() != n) throw FatalError("Scheme::initialise: particle store fields differ in length");
  if (ps.id.size() != n || ps.type.size() != n || ps.group.size() != n)
    throw FatalError("Scheme::initialise: particle store fields differ in length");
  const double rmin = settings_.rhoMinFactor * settings_.rho0, rmax = settings_.rhoMaxFactor * settings_.rho0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(ps.x[i]) && std::isfinite(ps.y[i]) && std::isfinite(ps.z[i]) &&
                        std::isfinite(double(ps.vx[i])) && std::isfinite(double(ps.vy[i])) &&
                        std::isfinite(double(ps.vz[i])) && std::isfinite(double(ps.mass[i]));
    if (!finite || !(ps.rho[i] >= rmin && ps.rho[i] <= rmax) || !(ps.mass[i] > 0)) {
      std::ostringstream os;
      os << "Scheme::initialise: particle id " << ps.id[i] << " at (" << ps.x[i] << ' ' << ps.y[i] << ' '
         << ps.z[i] << ") has a bad initial state (density " << ps.rho[i] << ", mass " << ps.mass[i]
         << "; density must lie in [" << rmin << ", " << rmax << "])";
      throw FatalError(os.str());
    }
  }
  if (settings_.dimension == 2)
    for (std::size_t i = 0; i < n; ++i)
      if (ps.y[i] != 0 || ps.vy[i] != 0)
        throw FatalError("Scheme::initialise: 2D needs y = 0 and vy = 0 (particle id " +
                         std::to_string(ps.id[i]) + ")");
  needSort_ = true;
  // A restart with SPS switched off must not carry (and write) a stale eddy viscosity.
  if (settings_.turbulence == TurbulenceType::none) ps.removeField("nuT");
  // Ghost-node walls read each boundary particle's vector to its wall (written by setupCase);
  // other walls carry none.
  const char* toWall[3] = {"toWallX", "toWallY", "toWallZ"};
  ghostReach_ = 0;
  if (settings_.boundary != BoundaryType::ghostNodeDBC) {
    for (const char* f : toWall) ps.removeField(f);
  } else {
    for (const char* f : toWall)
      if (!ps.hasField(f))
        throw FatalError(
            std::string("ghostNodeDBC walls need each boundary particle's vector to its wall, the "
                        "field '") +
            f +
            "' of particles.h5, which setupCase writes: run setupCase again (or start from a "
            "time folder of a ghostNodeDBC run)");
    const real *wx = ps.field("toWallX").data(), *wy = ps.field("toWallY").data(),
               *wz = ps.field("toWallZ").data();
    double reach = 0;
    for (std::size_t i = 0; i < ps.owned(); ++i)
      reach = std::max(
          reach, 2.0 * std::sqrt(double(wx[i]) * wx[i] + double(wy[i]) * wy[i] + double(wz[i]) * wz[i]));
    ghostReach_ = maxAll(reach);
  }
  eosAll(ps, false);
  ensureNeighbours(ps, 0.0, true);  // with a halo: migration and ghosts first
  // One evaluation for the first dt; it may set wall densities from their pressure (modified
  // DBC), which the first step does itself: keep the state as given, so a restart steps from
  // exactly what was written.
  std::vector<real> rhoGiven = ps.rho;
  const ForceStats st = evaluateForces(ps);
  ps.rho.swap(rhoGiven);
  stableDt_ = -maxAll(-deltaTLimit(st));
  integrator_->reset(ps);
  lastRemoved_ = 0;
  initialised_ = true;
}

std::size_t Scheme::checkState(ParticleStore& ps) {
  // One pass over owned particles: the blow-up check, fluid leaving the domain (counted),
  // fluid pressure (Eq. 10).
  const std::size_t n = ps.owned();
  const double rmin = settings_.rhoMinFactor * settings_.rho0, rmax = settings_.rhoMaxFactor * settings_.rho0;
  const double *x = ps.x.data(), *y = ps.y.data(), *z = ps.z.data();
  const real *vx = ps.vx.data(), *vy = ps.vy.data(), *vz = ps.vz.data(), *rho = ps.rho.data();
  real* p = ps.p.data();
  const std::uint8_t* type = ps.type.data();
  const TaitEOS eos = prm_.eos;
  const auto& lo = settings_.domainMin;
  const auto& hi = settings_.domainMax;
  const bool threeD = settings_.dimension == 3;
  std::size_t bad = ps.size(), outside = 0;
#pragma omp parallel for schedule(static) reduction(min : bad) reduction(+ : outside)
  for (std::size_t i = 0; i < n; ++i) {
    const double s = x[i] + y[i] + z[i] + double(vx[i]) + double(vy[i]) + double(vz[i]);
    const bool ok = std::isfinite(s) && rho[i] >= rmin && rho[i] <= rmax;  // NaN density fails too
    if (!ok) bad = std::min(bad, i);
    if (type[i] == 0) {
      p[i] = real(eos.pressure(rho[i]));
      outside += x[i] < lo[0] || x[i] > hi[0] || z[i] < lo[2] || z[i] > hi[2] ||
                 (threeD && (y[i] < lo[1] || y[i] > hi[1]));
    }
  }
  outsideCount_ = outside;
  return bad;
}

void Scheme::reportBlowUp(ParticleStore& ps, double t, std::size_t bad) {
  const double rmin = settings_.rhoMinFactor * settings_.rho0, rmax = settings_.rhoMaxFactor * settings_.rho0;
  std::ostringstream os;
  os.precision(8);
  std::uint64_t id = 0;
  std::array<double, 3> pos{0, 0, 0};
  if (bad < ps.size()) {
    const std::size_t i = bad;
    pos = {ps.x[i], ps.y[i], ps.z[i]};
    id = ps.id[i];
    os << "Particle blow-up at step " << stepIndex_ + 1 << " (t = " << t << " s): " << typeName(ps.type[i])
       << " particle id " << id << " at (" << pos[0] << ' ' << pos[1] << ' ' << pos[2] << ") velocity ("
       << ps.vx[i] << ' ' << ps.vy[i] << ' ' << ps.vz[i] << ") density " << ps.rho[i] << " (bounds [" << rmin
       << ", " << rmax << "]).";
  } else {
    os << "Particle blow-up at step " << stepIndex_ + 1 << " (t = " << t << " s) on another process.";
  }
  os << " The particles are left in the state at t = " << t - dtLast_ << " s.";
  integrator_->restore(ps);
  eosAll(ps, false);
  needSort_ = true;
  initialised_ = false;
  throw ParticleBlowUp(os.str(), id, pos, stepIndex_ + 1);
}

void Scheme::updateGhosts(ParticleStore& ps) {
  if (!halo_) return;
  const auto t0 = Clock::now();
  halo_->updateKinematics(ps);
  halo_->updatePressure(ps);
  timings_.communication += seconds(t0, Clock::now());
}

void Scheme::removeOutside(ParticleStore& ps) {
  if (outsideCount_ == 0) return;  // counted by checkState
  outsideCount_ = 0;
  needSort_ = true;
  const std::size_t n = ps.owned();
  const auto& lo = settings_.domainMin;
  const auto& hi = settings_.domainMax;
  const bool threeD = settings_.dimension == 3;
  std::vector<std::uint8_t> flags(n, 0);
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.type[i] != 0) continue;
    const bool out = ps.x[i] < lo[0] || ps.x[i] > hi[0] || ps.z[i] < lo[2] || ps.z[i] > hi[2] ||
                     (threeD && (ps.y[i] < lo[1] || ps.y[i] > hi[1]));
    flags[i] = out;
    count += out;
  }
  lastRemoved_ = count;
  if (!count) return;
  ps.eraseFlagged(flags);
  integrator_->erase(flags);
  totalRemoved_ += count;
  needSort_ = true;
}

double Scheme::step(ParticleStore& ps, double t, double dt) {
  if (!initialised_) throw FatalError("Scheme::step: call initialise() first (or again after a blow-up)");
  if (!(dt > 0) || !std::isfinite(dt)) throw FatalError("Scheme::step: bad time step " + std::to_string(dt));
  const auto t0 = Clock::now();
  const double nsBefore = timings_.neighbourSearch, fBefore = timings_.forces;
  const double cBefore = timings_.communication;
  lastRemoved_ = 0;
  if (halo_) {
    // Re-sort (and migrate) now if the mid-step evaluation could need it: no particle moves
    // more than dt/2 max|v| before it.
    double v2 = 0;
    const std::size_t n = ps.owned();
#pragma omp parallel for schedule(static) reduction(max : v2)
    for (std::size_t i = 0; i < n; ++i)
      v2 = std::max(v2,
                    double(ps.vx[i]) * ps.vx[i] + double(ps.vy[i]) * ps.vy[i] + double(ps.vz[i]) * ps.vz[i]);
    double flags[2] = {needSort_ ? 1.0 : 0.0, std::sqrt(v2)};
    const auto c0 = Clock::now();
    halo_->maxAll(flags, 2);
    timings_.communication += seconds(c0, Clock::now());
    if (flags[0] > 0 || dispSinceSort_ + 0.5 * dt * flags[1] > 0.5 * prm_.skin) needSort_ = true;
  }
  double limit = std::numeric_limits<double>::infinity();
  dtLast_ = dt;
  int evaluation = 0;
  integrator_->step(ps, rates_, dt, [&](double extra) {
    const double te = t + integrator_->evaluationTime(evaluation, dt);
    ensureNeighbours(ps, extra, evaluation++ == 0);
    limit = std::min(limit, deltaTLimit(evaluateForces(ps, te)));
  });
  const std::size_t bad = checkState(ps);  // also fluid pressure from density
  double disp = integrator_->stepDisplacement();
  if (halo_) {
    double v[4] = {disp, -limit, bad < ps.size() ? 1.0 : 0.0, outsideCount_ ? 1.0 : 0.0};
    const auto c0 = Clock::now();
    halo_->maxAll(v, 4);
    timings_.communication += seconds(c0, Clock::now());
    disp = v[0];
    limit = -v[1];
    if (v[2] > 0) reportBlowUp(ps, t + dt, bad);
    if (v[3] > 0) needSort_ = true;
  } else if (bad < ps.size()) {
    reportBlowUp(ps, t + dt, bad);
  }
  dispSinceSort_ += disp;
  if (!halo_) removeOutside(ps);  // decomposed: at the next step's re-sort, with the new halo
  ++stepIndex_;
  ++timings_.steps;
  timings_.particleSteps += ps.owned();
  const double all = seconds(t0, Clock::now());
  timings_.integration += all - (timings_.neighbourSearch - nsBefore) - (timings_.forces - fBefore) -
                          (timings_.communication - cBefore);
  stableDt_ = limit;
  return limit;
}

}  // namespace sph
