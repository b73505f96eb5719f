// wcsphSolver: weakly compressible SPH (paper Eq. 1-15) on the case's particles.
#include "SolverRun.hpp"
#include "core/ThreadPolicy.hpp"

using namespace sph;

int main(int argc, char** argv) {
  preferPassiveOpenMPWait(argc, argv);
  return runProgram([&] {
    ArgList args(
        "wcsphSolver",
        "Weakly compressible SPH solver: advances the particles of the start time folder to endTime,\n"
        "writing time folders as system/controlDict says. Ctrl-C / SIGTERM write the current state.");
    args.addNoFunctionObjectsOption();
    if (!args.parse(argc, argv)) return 0;
    return runSolver(args);
  });
}
