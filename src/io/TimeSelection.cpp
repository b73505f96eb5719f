#include "io/TimeSelection.hpp"

#include "core/Error.hpp"

namespace sph {

std::vector<TimeEntry> selectedTimes(const ArgList& args, const CaseDirectory& cd) {
  const std::vector<TimeEntry> all = cd.times();
  if (all.empty())
    throw FatalError(args.program() + ": no time folder with particles.h5 in '" + cd.root().string() + "'");
  if (!args.found("time") && !args.found("latestTime")) return all;
  std::vector<TimeEntry> sel;
  if (args.found("time")) sel = cd.selectTimes(args.get("time"));
  if (args.found("latestTime") && (sel.empty() || sel.back().name != all.back().name))
    sel.push_back(all.back());
  if (sel.empty()) {
    std::vector<std::string> names;
    for (const auto& t : all) names.push_back(t.name);
    throw FatalError(args.program() + ": no time folder matches -time '" + args.get("time") +
                     "'; time folders: " + joinNames(names));
  }
  return sel;
}

}  // namespace sph
