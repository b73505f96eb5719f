#pragma once
// OpenMP threads that wait passively (sleep) at the end of a parallel region unless the user
// chose otherwise: with the default active spinning, a solver sharing its cores with another
// process (a CI runner, a second case) slows down up to twenty-fold; sleeping costs a few
// per cent on an idle machine. libgomp reads OMP_WAIT_POLICY once, before main, so the
// program re-executes itself with it set (before any thread or MPI start).
namespace sph {
void preferPassiveOpenMPWait(int argc, char** argv);
}
