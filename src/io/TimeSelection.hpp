#pragma once
// The time folders a post-processing program works on: all of them, or those that -time
// RANGES and -latestTime select (OpenFOAM's flags). An empty selection is an error listing
// the time folders there are.
#include <string>
#include <vector>

#include "core/ArgList.hpp"
#include "io/CaseDirectory.hpp"

namespace sph {
std::vector<TimeEntry> selectedTimes(const ArgList& args, const CaseDirectory& cd);
}
