#pragma once
// Function objects (DESIGN §7): run inside the solver after every step (controlDict's
// `functions { NAME { type TYPE; ... } }`), or afterwards on saved time folders by
// postProcess, with the same code. Each is selected at run time by its `type` word and
// registers itself with one line:  SPH_REGISTER(FunctionObject, Probes, "probes");
//
// Output goes to postProcessing/NAME/<startTime>/FILE.dat (outputDir()), so a restarted run
// opens a new folder instead of overwriting.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/ParticleStore.hpp"

namespace sph {

struct FunctionObjectContext {
  std::filesystem::path caseRoot;
  std::string startTimeName;  // names the output folder
  double rho0 = 1000, c0 = 0, gamma = 7, h = 0;
  int dimension = 3;
  double nu = 1e-6;  // laminar kinematic viscosity [m2/s] (viscous forces)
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
  // Flushes files; called once at the end of the run.
  virtual void finish() {}

  // Every entry of controlDict's `functions` (an unknown type lists the registered ones).
  static std::vector<std::unique_ptr<FunctionObject>> readAll(const Dictionary& controlDict,
                                                              const FunctionObjectContext& ctx);

 protected:
  virtual void sample(const ParticleStore& ps, double time) = 0;
  // postProcessing/NAME/<startTime>/ (created on first use).
  std::filesystem::path outputDir() const;
  const FunctionObjectContext& context() const { return ctx_; }

 private:
  std::string name_;
  FunctionObjectContext ctx_;
  double interval_ = 0, nextTime_ = -1e300;
};

}  // namespace sph
