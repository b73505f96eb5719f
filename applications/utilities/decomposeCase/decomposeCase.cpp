// decomposeCase: splits the particles of time folders into processorN/<time>/ for
// `mpirun -np N wcsphSolver -parallel` (DESIGN §1, §6), as system/decomposeParDict says.
// Each processor folder gets its particles (in their original order), the run state and the
// subdomain boxes (uniform/decomposition). -dry-run reports load and halo size only.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numeric>

#include "core/ArgList.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "io/RunState.hpp"
#include "io/TimeFolderWriter.hpp"
#include "io/TimeSelection.hpp"
#include "parallel/DecompositionMethod.hpp"
#include "parallel/DecompositionReport.hpp"

using namespace sph;
namespace fs = std::filesystem;

namespace {

int run(const ArgList& args) {
  const CaseDirectory cd(args.caseDir());
  const Dictionary dict = Dictionary::read(cd.system("decomposeParDict"));
  const DecompositionSettings settings = DecompositionSettings::read(dict);
  const bool dry = args.found("dry-run");
  const auto times = selectedTimes(args, cd);
  if (!dry)
    for (const auto& p : cd.processorDirs()) {
      fs::remove_all(p);
      std::cout << "Removed " << p.filename().string() << "\n";
    }
  for (const auto& t : times) {
    const fs::path dir = cd.timePath(t.name);
    const ParticleStore all = readParticleFile(dir / "particles.h5");
    const Subdomains sub = decompose(dict, all, all.dimension, Communicator{});
    const auto owner = ownersOf(all, sub);
    std::cout << "Time " << t.name << ": " << all.size() << " particles into " << sub.size()
              << " subdomains (" << settings.method << ", balance "
              << (settings.balanceWork ? "work" : "particles") << ")\n";
    printDecompositionReport(std::cout, all, sub, owner, haloWidthEstimate(cd, all));
    dict.warnUnused(std::cerr);
    if (dry) continue;
    // The particles in subdomain order (stable: each keeps its original order), once.
    std::vector<std::uint32_t> order(all.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return owner[a] < owner[b]; });
    ParticleStore sorted = all;
    sorted.permute(order);
    const std::string stateText = readRunState(dir) ? readFileText(dir / runStateFile) : "";
    std::size_t begin = 0;
    for (int r = 0; r < sub.size(); ++r) {
      std::size_t end = begin;
      while (end < sorted.size() && owner[order[end]] == r) ++end;
      ParticleStore part;  // the metadata and fields of the case, particles [begin, end)
      part.groupNames = all.groupNames;
      part.dimension = all.dimension;
      part.dx = all.dx;
      part.h = all.h;
      part.time = all.time;
      part.timeIndex = all.timeIndex;
      for (const auto& [name, v] : all.fields()) part.addField(name);
      part.append(sorted, begin, end);
      begin = end;
      TextFiles extra{{decompositionFile, sub.text()}};
      if (!stateText.empty()) extra.push_back({runStateFile, stateText});
      const fs::path procDir = cd.root() / ("processor" + std::to_string(r));
      fs::create_directories(procDir);
      writeTimeFolder(procDir / t.name, part, extra);
      writeTemporalXdmf(procDir);
    }
    std::cout << "Wrote processor0 ... processor" << sub.size() - 1 << "/" << t.name << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return runProgram([&] {
    ArgList args("decomposeCase",
                 "Splits the particles of the time folders (all, or -time / -latestTime) into\n"
                 "processorN/<time>/ as system/decomposeParDict says (method slab | rcb).");
    args.addTimeOptions();
    args.addDryRunOption();
    if (!args.parse(argc, argv)) return 0;
    return run(args);
  });
}
