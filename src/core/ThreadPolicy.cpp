#include "core/ThreadPolicy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace sph {

void preferPassiveOpenMPWait(int /*argc*/, char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;  // the user's choice
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure: then run on with the default
}

}  // namespace sph
