#include "io/TimeName.hpp"

#include <algorithm>
#include <cstdio>

namespace sph {

std::string timeName(double t, int precision) {
  precision = std::clamp(precision, 1, 17);
  if (t == 0) return "0";  // also -0
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, t);
  return buf;
}

}  // namespace sph
