#include "SolverRun.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "StopSignal.hpp"
#include "boundary/Periodicity.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/PhysicalProperties.hpp"
#include "core/Progress.hpp"
#include "core/TimeControl.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "geometry/CaseBuilder.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "io/RunState.hpp"
#include "io/TimeFolderWriter.hpp"
#include "motion/TankMotion.hpp"
#include "parallel/HaloExchange.hpp"
#include "sph/ReadSchemeSettings.hpp"
#include "sph/Scheme.hpp"
#include "waves/WaveMaker.hpp"
#include "waves/sponge/SpongeLayer.hpp"

namespace sph {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The time folder the run starts from: the latest, or controlDict's startTime.
TimeEntry startFolder(const CaseDirectory& cd, const TimeControl& tc) {
  const auto times = cd.times();
  if (times.empty())
    throw FatalError("No time folder with particles.h5 in case '" + cd.root().string() +
                     "': run setupCase first");
  if (tc.startFromLatest()) return times.back();
  std::vector<std::string> names;
  for (const auto& t : times) {
    if (std::abs(t.value - tc.startTime()) <= 1e-9 * std::max(1.0, std::abs(t.value))) return t;
    names.push_back(t.name);
  }
  throw FatalError("startTime " + tc.timeName(tc.startTime()) +
                   " of system/controlDict has no time folder; valid: " + joinNames(names));
}

// A run state for a folder written without one (the tallest column from the fluid's extent).
RunState fallbackState(const ParticleStore& ps, const Dictionary* setupDict, const Communicator& comm) {
  RunState s;
  s.time = ps.time;
  s.timeIndex = ps.timeIndex;
  double zlo = INFINITY, zhi = -INFINITY;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] == 0) {
      zlo = std::min(zlo, ps.z[i]);
      zhi = std::max(zhi, ps.z[i]);
    }
  double ext[2] = {-zlo, zhi};
  comm.maxAll(ext, 2);
  zlo = -ext[0], zhi = ext[1];
  s.Hmax = zhi >= zlo ? zhi - zlo + ps.dx : 0;
  if (comm.parallel())
    throw FatalError(
        "The start time folder has no uniform/time (domain box): decompose a folder written by "
        "setupCase or wcsphSolver");
  domainBox(setupDict, ps, s.domainMin, s.domainMax);
  return s;
}

void printScheme(const SchemeSettings& s, std::size_t n, std::size_t nFluid, const Communicator& comm) {
  std::cout << "Scheme: " << s.combinationName() << ", " << toName(s.boundary) << " walls";
  if (s.boundary == BoundaryType::modifiedDBC) std::cout << " (beta " << s.beta << ")";
  std::cout << ", " << toName(s.integrator) << " integration (CFL " << s.cflNumber << ")";
  if (s.shifting != ShiftingType::none)
    std::cout << ", " << toName(s.shifting) << " shifting (A " << s.shiftingCoefficient
              << ", free surface div r < " << s.shiftingThreshold() << ")";
  std::cout << "\n";
  std::cout << "  dx = " << s.dx << " m, h = " << s.h() << " m, c0 = " << s.c0 << " m/s, rho0 = " << s.rho0
            << " kg/m3, nu = " << s.nu0 << " m2/s";
  if (s.viscosity == ViscosityType::artificial) std::cout << ", alpha = " << s.alpha;
  if (s.densityDiffusion != DensityDiffusionType::none) std::cout << ", delta = " << s.delta;
  std::cout << "\n  " << n << " particles (" << nFluid << " fluid), ";
  if (comm.parallel()) std::cout << comm.size() << " MPI processes x ";
  std::cout << omp_get_max_threads() << " OpenMP threads (OMP_WAIT_POLICY "
            << (std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "default") << ")\n";
}

// The stable time step the scheme asked for (before clipping to write times), over the run.
struct DeltaTRange {
  double smallest = INFINITY, largest = 0, tSmallest = 0;
  void add(double dt, double t) {
    if (dt < smallest) smallest = dt, tSmallest = t;
    largest = std::max(largest, dt);
  }
};

void printReport(const SchemeTimings& t, double wall, double output, double functions, std::size_t n,
                 std::size_t removed, const DeltaTRange& dts, const Communicator& comm,
                 const HaloExchange* halo) {
  std::cout << "\nEnd of run: " << t.steps << " steps in " << formatDuration(wall) << " ("
            << std::setprecision(4) << wall << " s wall), " << n << " particles";
  if (removed) std::cout << ", " << removed << " fluid particles removed outside the domain";
  std::cout << "\n";
  if (t.steps == 0) return;
  std::cout << "  deltaT from the stability limits: smallest " << std::setprecision(4) << dts.smallest
            << " s (at t = " << dts.tSmallest << " s), largest " << dts.largest << " s\n";
  const double particleSteps = double(comm.sum(t.particleSteps));
  const double perPS = particleSteps > 0 ? 1e9 * wall / particleSteps : 0;
  std::cout << "  " << std::setprecision(4) << perPS << " ns per particle per step (whole loop; scheme alone "
            << comm.max(t.total()) * 1e9 / particleSteps << " ns), " << t.evaluations
            << " force evaluations, " << t.sorts << " re-sorts\n";
  if (const std::uint64_t f = comm.sum(t.correctionFallbacks))
    std::cout << "  CSPM: " << f
              << " particle evaluations fell back to the uncorrected kernel (docs/models.md)\n";
  if (halo) {
    const double bytes = double(comm.sum(halo->bytesSent())) / double(comm.size()) / double(t.steps);
    std::cout << "  " << comm.size() << " processes: " << std::setprecision(4) << perPS * comm.size()
              << " ns x process per particle per step; halo and migration " << bytes / 1e3
              << " kB sent per step per process (mean); " << comm.sum(halo->migrated())
              << " particles migrated, " << halo->rebalances() << " re-balancings\n";
  }
  const double other = std::max(0.0, wall - t.total() - output - functions);
  std::cout << std::setprecision(4);
  auto line = [&](const char* what, double s) {
    std::cout << "  " << std::left << std::setw(18) << what << std::right << std::setw(10)
              << std::setprecision(4) << s << " s " << std::setw(6) << std::setprecision(3)
              << (wall > 0 ? 100 * s / wall : 0) << " %\n";
  };
  std::cout << "Time per phase:\n";
  line("neighbour search", t.neighbourSearch);
  line("forces", t.forces);
  line("integration", t.integration);
  line("communication", t.communication);
  line("function objects", functions);
  line("output", output);
  line("other", other);
}

}  // namespace

int runSolver(const ArgList& args, const Communicator& comm) {
  const auto tStart = Clock::now();
  installStopHandlers();
  std::streambuf* coutBuffer = std::cout.rdbuf();
  std::ostringstream discarded;
  if (!comm.master()) std::cout.rdbuf(discarded.rdbuf());  // one log: process 0's
  struct RestoreCout {
    std::streambuf* b;
    ~RestoreCout() { std::cout.rdbuf(b); }
  } restoreCout{coutBuffer};
  const CaseDirectory cd(args.caseDir());
  // A decomposed run reads and writes processorN/ (DESIGN §6); dictionaries are the case's.
  const CaseDirectory data(comm.parallel() ? cd.root() / ("processor" + std::to_string(comm.rank()))
                                           : cd.root());
  if (comm.parallel() && !fs::is_directory(data.root()))
    throw FatalError("No " + data.root().string() + ": run decomposeCase first (system/decomposeParDict)");
  const fs::path controlPath = cd.system("controlDict");
  const Dictionary control = Dictionary::read(controlPath);
  TimeControl tc(control);
  if (comm.master())
    if (const std::size_t n = removeStaleTemporaries(cd.root()))
      std::cout << "Removed " << n << " temporary entries left by an interrupted writer\n";
  comm.barrier();

  const TimeEntry start = startFolder(data, tc);
  if (comm.min(start.value) != comm.max(start.value))
    throw FatalError("The processor folders do not share their latest time (" + data.root().string() + ": " +
                     start.name + "): reconstruct and decompose again");
  ParticleStore ps = readParticleFile(data.timePath(start.name) / "particles.h5");
  std::optional<Dictionary> setupDict;
  if (fs::exists(cd.system("setupDict"))) setupDict = Dictionary::read(cd.system("setupDict"));
  const auto saved = readRunState(data.timePath(start.name));
  RunState state = saved ? *saved : fallbackState(ps, setupDict ? &*setupDict : nullptr, comm);
  double t = saved ? state.time : ps.time;
  std::cout << (start.value > 0 ? "Restarting" : "Starting") << " from time " << start.name << " (step "
            << state.timeIndex << ")" << (comm.parallel() ? " in processor*/" : "") << "\n";

  const Dictionary physDict = Dictionary::read(cd.constant("physicalProperties"));
  const Dictionary sphDict = Dictionary::read(cd.constant("sphProperties"));
  const PhysicalProperties phys = PhysicalProperties::read(physDict);
  SchemeSettings s = readSchemeSettings(sphDict, phys, ps.dimension, ps.dx, state.Hmax);
  s.maxDeltaT = tc.maxDeltaT();
  for (int d = 0; d < 3; ++d) {
    s.domainMin[std::size_t(d)] = state.domainMin[d];
    s.domainMax[std::size_t(d)] = state.domainMax[d];
  }
  if (s.dimension == 2) s.domainMin[1] = -1, s.domainMax[1] = 1;
  const Periodicity periodic = readPeriodicity(sphDict, s.dimension, state.domainMin, state.domainMax);
  for (int d = 0; d < 3; ++d)
    if (periodic.on[std::size_t(d)])  // particles wrap around: never outside in this direction
      s.domainMin[std::size_t(d)] = -unboundedCoordinate, s.domainMax[std::size_t(d)] = unboundedCoordinate;
  ps.h = s.h();
  const auto scheme = Scheme::create(s);
  std::unique_ptr<HaloExchange> halo;
  if (comm.parallel() || periodic.any()) {
    if (s.integrator != IntegratorType::symplectic)
      throw FatalError("timeIntegration " + std::string(toName(s.integrator)) +
                       " is not available with -parallel (its previous-step history does not migrate); "
                       "use symplectic in constant/sphProperties");
    DecompositionSettings ds;
    std::unique_ptr<DecompositionMethod> method;
    if (comm.parallel() && fs::exists(cd.system("decomposeParDict"))) {
      const Dictionary dd = Dictionary::read(cd.system("decomposeParDict"));
      ds = DecompositionSettings::read(dd);
      method = DecompositionMethod::create(dd);
    }
    Subdomains whole{"none", s.dimension, {Box{}}};  // a serial run: one box, all space
    halo = std::make_unique<HaloExchange>(
        comm, comm.parallel() ? Subdomains::read(data.timePath(start.name)) : whole, ds, std::move(method),
        periodic);
    scheme->setHalo(halo.get());
  }
  // Wave makers and absorbing zones of constant/waveProperties (DESIGN §5), if any.
  std::vector<std::unique_ptr<WaveMaker>> waveMakers;
  std::vector<std::unique_ptr<SpongeLayer>> sponges;
  std::optional<Dictionary> waveDict;
  if (fs::exists(cd.constant("waveProperties"))) {
    waveDict = Dictionary::read(cd.constant("waveProperties"));
    WaveMakerContext wctx;
    wctx.g = phys.g.norm();
    wctx.rho0 = s.rho0;
    wctx.h = s.h();
    wctx.dx = s.dx;
    wctx.dimension = s.dimension;
    wctx.comm = comm.parallel() ? &comm : nullptr;
    for (int d = 0; d < 3; ++d)
      if (periodic.on[std::size_t(d)]) wctx.period[d] = periodic.upper[d] - periodic.lower[d];
    wctx.caseRoot = cd.root();
    wctx.startTimeName = start.name;
    wctx.startTime = start.value;
    waveMakers = WaveMaker::readAll(*waveDict, wctx);
    WaveMaker::readStateFile(waveMakers, data.timePath(start.name).string());
    if (waveDict->found("absorbingZones")) {
      const Dictionary& zones = waveDict->subDict("absorbingZones");
      for (const std::string& key : zones.keys()) {
        const Dictionary& z = zones.subDict(key);
        z.getChoice("type", {"sponge"});  // the one kind so far (an unknown word lists it)
        // Leapfrog (Verlet's 2 dt step) is unstable under damping: its parasitic root grows
        // by about 1 + gamma dt per step, and the sponge's gamma ~ alpha c0 / h is too large
        // for the Euler step every 40 steps to hold (regularWaves2D blew up at step 65).
        if (s.integrator == IntegratorType::verlet)
          sphDict.subDict("timeIntegration")
              .error("type",
                     "verlet cannot run with a sponge layer (constant/waveProperties absorbingZones " + key +
                         "): its leapfrog step is unstable under the sponge's strong damping; "
                         "valid with a sponge: symplectic");
        sponges.push_back(std::make_unique<SpongeLayer>(z, s.h(), s.c0, s.dimension));
        scheme->addForceTerm(sponges.back().get());
      }
    }
    for (const auto& w : waveMakers) std::cout << "Wave maker " << w->name() << "\n";
    for (const auto& z : sponges)
      std::cout << "Sponge layer from x = " << z->x0() << " m over " << z->length() << " m (alpha "
                << z->alpha() << (z->linear() ? ", linear form" : "") << ")\n";
  }
  // A moving tank (constant/motionProperties), solved in its frame.
  std::unique_ptr<TankMotion> tankMotion;
  std::optional<Dictionary> motionDict;
  if (fs::exists(cd.constant("motionProperties"))) {
    motionDict = Dictionary::read(cd.constant("motionProperties"));
    tankMotion = TankMotion::read(*motionDict, s.dimension);
    scheme->addForceTerm(tankMotion.get());
    std::cout << tankMotion->describe() << "\n";
  }
  printScheme(s, comm.sum(ps.size()), comm.sum(ps.count(ParticleType::fluid)), comm);
  for (int d = 0; d < 3; ++d)
    if (periodic.on[std::size_t(d)])
      std::cout << "  periodic in "
                << "xyz"[d] << ": period " << periodic.upper[d] - periodic.lower[d] << " m ("
                << periodic.lower[d] << " to " << periodic.upper[d] << ")\n";
  scheme->initialise(ps);

  FunctionObjectContext ctx{cd.root(), start.name, s.rho0, s.c0, s.gamma, s.h(), s.dimension, s.nu0};
  ctx.comm = comm.parallel() ? &comm : nullptr;
  ctx.startTime = start.value;
  ctx.g = Vec3(s.gravity[0], s.gravity[1], s.gravity[2]);
  for (int d = 0; d < 3; ++d)
    if (periodic.on[std::size_t(d)]) ctx.period[d] = periodic.upper[d] - periodic.lower[d];
  std::vector<std::unique_ptr<FunctionObject>> functions;
  if (!args.found("noFunctionObjects")) functions = FunctionObject::readAll(control, ctx);
  control.warnUnused(std::cerr);
  physDict.warnUnused(std::cerr);
  if (waveDict) waveDict->warnUnused(std::cerr);
  if (motionDict) motionDict->warnUnused(std::cerr);
  sphDict.warnUnused(std::cerr);

  tc.setCurrentTime(t);
  std::int64_t index = state.timeIndex;
  double dt = state.deltaT > 0 ? state.deltaT : std::min(tc.deltaT0(), scheme->stableDeltaT());
  std::vector<std::string> written;
  double outputSeconds = 0, functionSeconds = 0;
  std::string lastWritten;
  const auto write = [&](double nextDt) {
    const auto t0 = Clock::now();
    const std::string name = tc.timeName(t);
    state.time = t;
    state.timeIndex = index;
    state.deltaT = nextDt;
    ps.time = t;
    ps.timeIndex = index;
    ps.dropGhosts();  // owned particles only; the next step builds the halo anew
    TextFiles extra{{runStateFile, runStateText(state, name)}};
    if (!waveMakers.empty()) extra.push_back({waveMakerStateFile, WaveMaker::stateFileText(waveMakers, t)});
    if (halo && comm.parallel()) extra.push_back({decompositionFile, halo->subdomains().text()});
    writeTimeFolder(data.timePath(name), ps, extra);
    written.push_back(name);
    for (const std::string& old : tc.toPurge(written)) {
      fs::remove_all(data.timePath(old));
      written.erase(std::find(written.begin(), written.end(), old));
    }
    writeTemporalXdmf(data.root());
    scheme->invalidateNeighbours();  // the next step sorts as a restart from this folder does
    lastWritten = name;
    outputSeconds += since(t0);
    std::cout << "Writing time = " << name << std::endl;
  };

  std::cout << "\nStarting time loop: t = " << t << " s to endTime = " << tc.endTime()
            << " s, initial deltaT = " << dt << " s\n"
            << std::endl;
  Progress progress(t, tc.endTime(), 5.0);
  const auto loopStart = Clock::now();
  auto lastReRead = loopStart;
  bool stopped = false;
  DeltaTRange dts;
  while (tc.running(t)) {
    // Decisions every process must take together: stop on a signal, re-read controlDict.
    double flags[2] = {stopRequested() ? 1.0 : 0.0,
                       tc.runTimeModifiable() && comm.master() && since(lastReRead) > 2.0 ? 1.0 : 0.0};
    comm.maxAll(flags, 2);
    if (flags[0] > 0) {
      std::cout << (stopRequested() ? stopSignalName() : "A stop signal") << " received at t = " << t
                << " s: writing the current state and stopping" << std::endl;
      if (lastWritten != tc.timeName(t)) write(dt);
      stopped = true;
      break;
    }
    const double dtStep = tc.clipDeltaT(t, dt);
    for (auto& w : waveMakers) w->prescribe(ps, t, dtStep);  // paddle velocities over the step
    double next = 0;
    try {
      next = scheme->step(ps, t, dtStep);
    } catch (const ParticleBlowUp& e) {
      std::cout << e.what() << "\nWriting the last good state (t = " << t << " s) and stopping." << std::endl;
      if (lastWritten != tc.timeName(t)) write(dtStep);
      comm.barrier();
      throw FatalError(std::string("The run stopped on a blow-up: ") + e.what() +
                       " Reduce cflNumber or deltaT, or check the case set-up.");
    }
    t += dtStep;
    ++index;
    if (const std::size_t r = comm.sum(scheme->lastRemoved())) {
      state.removedParticles += r;
      std::cout << "Removed " << r << " fluid particles outside the domain at t = " << t << " s (total "
                << state.removedParticles << ")" << std::endl;
    }
    if (std::any_of(functions.begin(), functions.end(), [&](const auto& f) { return f->due(t); })) {
      const auto t0 = Clock::now();
      scheme->updateGhosts(ps);  // neighbours of the sampled particles, current
      for (auto& f : functions) f->step(ps, t);
      functionSeconds += since(t0);
    }
    if (flags[1] > 0) {
      lastReRead = Clock::now();
      if (tc.reReadIfModified(controlPath)) std::cout << "Re-read " << controlPath.string() << std::endl;
    }
    dt = next;
    dts.add(next, t);
    double due = tc.writeDue(t, index, since(loopStart)) || !tc.running(t) ? 1.0 : 0.0;
    comm.maxAll(&due, 1);  // a clock-time schedule: process 0's clock decides for all
    if (due > 0) write(dt);
    progress.update(std::cout, t, long(index), dtStep);
  }
  if (!stopped && lastWritten != tc.timeName(t)) write(dt);
  for (auto& f : functions) f->finish();
  progress.update(std::cout, t, long(index), dt, true);
  printReport(scheme->timings(), since(loopStart), outputSeconds, functionSeconds, comm.sum(ps.owned()),
              state.removedParticles, dts, comm, halo.get());
  std::cout << "Finished in " << formatDuration(since(tStart)) << (stopped ? " (stopped by signal)" : "")
            << std::endl;
  return 0;
}

}  // namespace sph
