#include "core/ThreadPolicy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace sph {

void preferPassiveOpenMPWait(int /*argc*/, char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;  // the user's choice
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  // The program's own path, not /proc/self/exe: the process keeps its name (ps, pkill wcsphSolver).
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return;
  path[n] = '\0';
  ::execv(path, argv);  // returns only on failure: then run on with the default
}

}  // namespace sph
