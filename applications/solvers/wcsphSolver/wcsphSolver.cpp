// wcsphSolver: weakly compressible SPH (paper Eq. 1-15) on the case's particles, serially or
// as `mpirun -np N wcsphSolver -parallel` on a decomposed case (DESIGN §6).
#include <optional>

#include "SolverRun.hpp"
#include "core/ThreadPolicy.hpp"
#include "parallel/ParallelProgram.hpp"

using namespace sph;

int main(int argc, char** argv) {
  preferPassiveOpenMPWait(argc, argv);
  std::optional<MpiSession> mpi;
  if (wantsParallel(argc, argv)) mpi.emplace(argc, argv);
  const Communicator comm = mpi ? Communicator::world() : Communicator{};
  return runParallelProgram(comm, [&] {
    ArgList args(
        "wcsphSolver",
        "Weakly compressible SPH solver: advances the particles of the start time folder to endTime,\n"
        "writing time folders as system/controlDict says. Ctrl-C / SIGTERM write the current state.\n"
        "With -parallel (under mpirun) each process runs processorN/ of a decomposed case.");
    args.addNoFunctionObjectsOption();
    args.addParallelOption();
    if (!args.parse(argc, argv)) return 0;
    return runSolver(args, comm);
  });
}
