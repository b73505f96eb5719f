#pragma once
// Function objects (DESIGN §7): run inside the solver after every step (controlDict's
// `functions { NAME { type TYPE; ... } }`), or afterwards on saved time folders by
// postProcess, with the same code. Each is selected at run time by its `type` word and
// registers itself with one line:  SPH_REGISTER(FunctionObject, Probes, "probes");
//
// Output goes to postProcessing/NAME/<startTime>/FILE.dat (outputDir()), so a restarted run
// opens a new folder instead of overwriting.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "parallel/Communicator.hpp"
#include "particles/ParticleStore.hpp"

namespace sph {

struct FunctionObjectContext {
  std::filesystem::path caseRoot;
  std::string startTimeName;  // names the output folder
  double rho0 = 1000, c0 = 0, gamma = 7, h = 0;
  int dimension = 3;
  double nu = 1e-6;  // laminar kinematic viscosity [m2/s] (viscous forces)
  Vec3 g{0, 0, -9.81};  // gravity [m/s2] (hydrostatic corrections)
  // The run's processes (MPI): each samples its owned particles (ghosts as neighbours), the
  // results are reduced over all, and process 0 writes. nullptr: serial.
  const Communicator* comm = nullptr;
  // Period lengths of periodic directions (0: not periodic): distances to sample points are
  // taken to the nearest periodic image.
  Vec3 period{0, 0, 0};
  // The time a solver run starts from (> 0: a restart). Sampling then goes on at the first
  // multiple of the interval after it, as the uninterrupted run would; postProcess leaves 0.
  double startTime = 0;
};

// The offset a - b taken to the nearest periodic image when L > 0.
inline double periodicOffset(double a, double b, double L) {
  const double d = a - b;
  return L > 0 ? d - L * std::round(d / L) : d;
}

// postProcessing/NAME/<startTime>/ under a case root, created on first use: where function
// objects and wave makers write their records (a restart opens a new folder).
std::filesystem::path postProcessingDir(const std::filesystem::path& caseRoot, const std::string& name,
                                        const std::string& startTimeName);

// Sampling every `interval` seconds of simulated time (0: every call): due() at or after the next
// multiple of the interval, advance() after sampling. A run that starts at startTime > 0 (a
// restart) first samples at the next multiple after it, as the uninterrupted run would.
class SampleSchedule {
 public:
  explicit SampleSchedule(double interval = 0, double startTime = 0) : interval_(interval) {
    if (startTime > 0) advance(startTime);
  }
  bool due(double time) const { return time + 1e-12 * std::max(1.0, std::abs(time)) >= next_; }
  void advance(double time) {
    if (interval_ > 0) next_ = (std::floor(time / interval_ + 1e-9) + 1) * interval_;
  }

 private:
  double interval_ = 0, next_ = -1e300;
};

class FunctionObject {
 public:
  using Selector =
      Registry<FunctionObject, const std::string&, const Dictionary&, const FunctionObjectContext&>;
  FunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& ctx);
  virtual ~FunctionObject() = default;

  const std::string& name() const { return name_; }
  // Called after every step with the new state; samples when its own interval is due
  // (`writeInterval` in seconds of simulated time, default every call).
  void step(const ParticleStore& ps, double time);
  // Whether step() at this time samples (its interval is due).
  bool due(double time) const;
  // Flushes files; called once at the end of the run.
  virtual void finish() {}

  // Every entry of controlDict's `functions` (an unknown type lists the registered ones),
  // except those with `enabled no;` (postProcess -func NAME runs them).
  static std::vector<std::unique_ptr<FunctionObject>> readAll(const Dictionary& controlDict,
                                                              const FunctionObjectContext& ctx);

 protected:
  virtual void sample(const ParticleStore& ps, double time) = 0;
  // postProcessing/NAME/<startTime>/ (created on first use).
  std::filesystem::path outputDir() const;
  // Whether this process writes the files (process 0, or a serial run).
  bool writes() const { return !ctx_.comm || ctx_.comm->master(); }
  // Sums over the run's processes, in place (nothing in a serial run).
  void sumAll(double* v, int n) const {
    if (ctx_.comm) ctx_.comm->sumAll(v, n);
  }
  std::vector<double> gatherAll(const std::vector<double>& v) const {
    return ctx_.comm ? ctx_.comm->allGatherv(v) : v;
  }
  const FunctionObjectContext& context() const { return ctx_; }

 private:
  std::string name_;
  FunctionObjectContext ctx_;
  SampleSchedule schedule_;
};

}  // namespace sph
