// postProcess: runs function objects of system/controlDict (`functions`) on saved time folders,
// with the same code the solver runs every step (DESIGN §7). Output goes to
// postProcessing/NAME/<first selected time>/, so it never overwrites the solver's folder of a
// run that started at another time.
//   postProcess -func NAME [-func ...] [-time RANGES | -latestTime]
#include <iostream>

#include "boundary/Periodicity.hpp"
#include "core/ArgList.hpp"
#include "core/Dictionary.hpp"
#include "core/PhysicalProperties.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "io/RunState.hpp"
#include "io/TimeSelection.hpp"

using namespace sph;

namespace {

int postProcess(const ArgList& args) {
  const CaseDirectory cd(args.caseDir());
  const Dictionary control = Dictionary::read(cd.system("controlDict"));
  const std::vector<TimeEntry> times = selectedTimes(args, cd);
  const PhysicalProperties phys =
      PhysicalProperties::read(Dictionary::read(cd.constant("physicalProperties")));

  // Only the named function objects (a name not in controlDict lists those that are).
  const Dictionary* fns = control.isDict("functions") ? control.subDictPtr("functions") : nullptr;
  const std::vector<std::string> names = fns ? fns->keys() : std::vector<std::string>{};
  Dictionary list;
  for (const std::string& name : args.values("func")) {
    if (!fns || !fns->isDict(name))
      throw FatalError("postProcess: no function object '" + name + "' in " +
                       cd.system("controlDict").string() + "; valid: " + joinNames(names));
    Dictionary d = fns->subDict(name);
    d.set("enabled", "yes");  // named here: run even if the solver skips it
    list.setDict(name, d);
  }
  Dictionary all;
  all.setDict("functions", list);

  ParticleStore ps = readParticleFile(cd.timePath(times.front().name) / "particles.h5");  // h, dimension
  FunctionObjectContext ctx{cd.root(), times.front().name, phys.rho0, 0, 7, ps.h, ps.dimension, phys.nu};
  ctx.g = phys.g;
  // Periodic directions of the run: sample distances to the nearest image.
  if (const auto state = readRunState(cd.timePath(times.front().name));
      state && std::filesystem::exists(cd.constant("sphProperties"))) {
    const Periodicity per = readPeriodicity(Dictionary::read(cd.constant("sphProperties")), ps.dimension,
                                            state->domainMin, state->domainMax);
    for (int d = 0; d < 3; ++d)
      if (per.on[std::size_t(d)]) ctx.period[d] = per.upper[d] - per.lower[d];
  }
  auto functions = FunctionObject::readAll(all, ctx);
  for (const auto& t : times) {
    if (&t != &times.front()) ps = readParticleFile(cd.timePath(t.name) / "particles.h5");
    for (auto& f : functions) f->step(ps, t.value);
    std::cout << "Time = " << t.name << ": " << ps.size() << " particles" << std::endl;
  }
  for (auto& f : functions) f->finish();
  for (const auto& f : functions)
    std::cout << "wrote " << (cd.root() / "postProcessing" / f->name() / times.front().name).string()
              << "/\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return runProgram([&] {
    ArgList args("postProcess",
                 "Runs function objects of system/controlDict on saved time folders (the same code as\n"
                 "wcsphSolver runs during a run); output in postProcessing/NAME/<first time>/.");
    args.addOption("func", "NAME", "a function object of controlDict's functions (repeat for several)");
    args.addTimeOptions();
    if (!args.parse(argc, argv)) return 0;
    if (args.values("func").empty()) throw FatalError("postProcess: give -func NAME (see postProcess -help)");
    return postProcess(args);
  });
}
