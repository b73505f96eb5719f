#pragma once
// The time loop of wcsphSolver: start (or restart from the latest time folder), step the
// scheme, run function objects, write time folders on the controlDict schedule, stop cleanly
// on a signal or a blow-up, and report where the time went.
#include "core/ArgList.hpp"
#include "parallel/Communicator.hpp"

namespace sph {
int runSolver(const ArgList& args, const Communicator& comm);
}
