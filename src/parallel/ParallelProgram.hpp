#pragma once
// Running a program body on every process: a FatalError on any one process prints its message
// (with the process number) and stops all of them (MPI_Abort), never leaving the others
// waiting in a collective call. Without MPI it behaves as runProgram.
#include <functional>

#include "parallel/Communicator.hpp"

namespace sph {

// True when argv holds -parallel (before ArgList has parsed it: MPI must start first).
bool wantsParallel(int argc, char** argv);

int runParallelProgram(const Communicator& comm, const std::function<int()>& body);

}  // namespace sph
