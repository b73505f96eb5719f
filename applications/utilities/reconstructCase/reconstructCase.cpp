// reconstructCase: merges processorN/<time>/ into <time>/ (DESIGN §1): all times, -time,
// -latestTime, or -newTimes (those not reconstructed yet). Particles are put in id order,
// the order setupCase writes, so that decomposeCase then reconstructCase gives back the
// same data bit for bit.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>

#include "core/ArgList.hpp"
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "io/RunState.hpp"
#include "io/TimeFolderWriter.hpp"
#include "io/TimeSelection.hpp"

using namespace sph;
namespace fs = std::filesystem;

namespace {

int run(const ArgList& args) {
  const CaseDirectory cd(args.caseDir());
  const auto procs = cd.processorDirs();
  if (procs.empty())
    throw FatalError("No processor folders in case '" + cd.root().string() + "': run decomposeCase first");
  const CaseDirectory first(procs.front());
  std::vector<TimeEntry> times = selectedTimes(args, first);
  if (args.found("newTimes")) {
    std::vector<TimeEntry> fresh;
    for (const auto& t : times)
      if (!fs::exists(cd.timePath(t.name) / "particles.h5")) fresh.push_back(t);
    times = fresh;
  }
  for (const auto& t : times) {
    ParticleStore all;
    for (std::size_t r = 0; r < procs.size(); ++r) {
      const fs::path f = procs[r] / t.name / "particles.h5";
      if (!fs::exists(f))
        throw FatalError("Time " + t.name + " is missing in " + procs[r].string() + " (" + f.string() + ")");
      ParticleStore part = readParticleFile(f);
      if (r == 0) {
        all = std::move(part);
        continue;
      }
      if (part.groupNames != all.groupNames || part.dimension != all.dimension)
        throw FatalError(f.string() + " has other groups or dimension than " + procs[0].string());
      for (const auto& [name, v] : part.fields())
        if (!all.hasField(name)) all.addField(name);
      all.append(part);
    }
    std::vector<std::uint32_t> order(all.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return all.id[a] < all.id[b]; });
    all.permute(order);
    TextFiles extra;
    const fs::path state = procs[0] / t.name / runStateFile;
    if (fs::exists(state)) extra.push_back({runStateFile, readFileText(state)});
    writeTimeFolder(cd.timePath(t.name), all, extra);
    std::cout << "Reconstructed time " << t.name << ": " << all.size() << " particles from " << procs.size()
              << " processors" << std::endl;
  }
  if (times.empty()) std::cout << "No new times to reconstruct" << std::endl;
  writeTemporalXdmf(cd.root());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return runProgram([&] {
    ArgList args("reconstructCase",
                 "Merges processorN/<time>/ into <time>/ for all times, -time RANGES, -latestTime,\n"
                 "or -newTimes (the times not yet in the case folder).");
    args.addTimeOptions();
    args.addBoolOption("newTimes", "only the times that are not yet reconstructed");
    if (!args.parse(argc, argv)) return 0;
    return run(args);
  });
}
