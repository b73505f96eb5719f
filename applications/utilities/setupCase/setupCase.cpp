// setupCase: builds the initial particles 0/particles.h5 from system/setupDict.
#include <sys/resource.h>

#include <cstdio>
#include <iomanip>
#include <iostream>

#include "core/ArgList.hpp"
#include "geometry/CaseBuilder.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "io/RunState.hpp"
#include "io/TimeFolderWriter.hpp"

using namespace sph;

namespace {
double peakResidentMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kilobytes on Linux
}
}  // namespace

int main(int argc, char** argv) {
  return runProgram([&] {
    ArgList args("setupCase", "Builds the initial particle set 0/particles.h5 from system/setupDict.");
    args.addDryRunOption();
    if (!args.parse(argc, argv)) return 0;
    CaseDirectory cd(args.caseDir());
    const Dictionary setup = Dictionary::read(cd.system("setupDict"));
    const Dictionary sphProps = Dictionary::read(cd.constant("sphProperties"));
    const Dictionary physDict = Dictionary::read(cd.constant("physicalProperties"));
    const PhysicalProperties phys = PhysicalProperties::read(physDict);
    CaseBuildResult r = buildCase(setup, sphProps, phys, cd.root());
    setup.warnUnused(std::cerr);
    for (const auto& w : r.warnings) std::cerr << "Warning: " << w << '\n';

    const ParticleStore& ps = r.particles;
    std::cout << "setupCase: " << ps.dimension << "D, dx = " << ps.dx << " m, h = " << r.h << " m\n";
    for (const auto& g : r.groups)
      std::cout << "  " << std::left << std::setw(20) << g.name << std::setw(10) << g.role << std::right
                << std::setw(12) << g.count << " particles\n";
    for (const auto& f : r.fluidLayered)
      std::cout << "  " << f.particles << " fluid particles in " << f.layers << " layers fitted to '"
                << f.entry << "'\n";
    if (r.droppedNearWalls)
      std::cout << "  " << r.droppedNearWalls
                << " fluid particles dropped: closer than minWallDistance·dx = " << r.minWallDistance
                << " dx to a boundary particle\n";
    if (r.relaxation)
      std::cout << "  " << r.relaxation->moved << " fluid particles relaxed beside bodies in "
                << r.relaxation->iterations << " moves: mean h|sum V grad W| " << r.relaxation->before
                << " -> " << r.relaxation->after << ", largest displacement "
                << r.relaxation->largestDisplacement << " dx\n";
    if (r.droppedPeriodic)
      std::cout << "  " << r.droppedPeriodic << " particles dropped: on another across a periodic face\n";
    std::cout << "  total " << ps.size() << " particles (fluid " << ps.count(ParticleType::fluid) << ", wall "
              << ps.count(ParticleType::wall) << ", paddle " << ps.count(ParticleType::paddle)
              << ", structure " << ps.count(ParticleType::structure) << ")\n";
    // Store: 3 positions (f64), 3 velocities, density, pressure, mass (real), id, type, group.
    const double bytes = 3 * 8.0 + 6 * sizeof(real) + 8 + 1 + 2;
    std::cout << "  memory of the particle store " << std::setprecision(3) << ps.size() * bytes / 1048576.0
              << " MiB (" << bytes << " bytes per particle); setupCase's peak resident memory "
              << peakResidentMiB() << " MiB\n";
    std::cout << "  domain (" << r.domainMin.transpose() << ") (" << r.domainMax.transpose() << ")\n";
    std::cout << "  tallest fluid column " << r.Hmax << " m, c0 = " << r.c0
              << " m/s, suggested initial deltaT = " << 0.2 * r.h / r.c0 << " s (CFL 0.2)\n";
    if (args.found("dry-run")) {
      std::cout << "dry run: nothing written\n";
      return 0;
    }
    RunState state;  // what the solver derives c0 and the domain from
    state.Hmax = r.Hmax;
    state.domainMin = r.domainMin;
    state.domainMax = r.domainMax;
    writeTimeFolder(cd.timePath("0"), ps, {{runStateFile, runStateText(state, "0")}});
    writeTemporalXdmf(cd.root());
    std::cout << "wrote " << (cd.timePath("0") / "particles.h5").string() << "\n";
    return 0;
  });
}
