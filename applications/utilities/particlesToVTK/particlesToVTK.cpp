// particlesToVTK: the time folders' particles.h5 as VTK/<case>_<n>.vtp and the ParaView series
// VTK/<case>.pvd (DESIGN §1). <n> is the time index of the folder, or its place in the list of
// time folders where time indices repeat.
#include <algorithm>
#include <iostream>
#include <map>
#include <set>

#include "core/ArgList.hpp"
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "io/TimeSelection.hpp"
#include "io/VtkWriter.hpp"

namespace {

using namespace sph;
namespace fs = std::filesystem;

// Output file name of every time folder: <case>_<timeIndex>.vtp, or <case>_<place>.vtp.
std::map<std::string, std::string> vtpNames(const CaseDirectory& cd, const std::vector<TimeEntry>& all) {
  std::vector<std::int64_t> index;
  for (const auto& t : all)
    index.push_back(readParticleFileInfo(cd.timePath(t.name) / "particles.h5").timeIndex);
  const bool unique = std::set<std::int64_t>(index.begin(), index.end()).size() == index.size();
  std::map<std::string, std::string> names;
  for (std::size_t i = 0; i < all.size(); ++i)
    names[all[i].name] =
        cd.caseName() + "_" + std::to_string(unique ? index[i] : static_cast<std::int64_t>(i)) + ".vtp";
  return names;
}

// Every <case>_<n>.vtp in VTK/ with its time (from the time folders, else from the old .pvd).
std::vector<std::pair<double, std::string>> series(const fs::path& vtkDir, const std::string& caseName,
                                                   std::map<std::string, double> known) {
  const fs::path pvd = vtkDir / (caseName + ".pvd");
  if (fs::exists(pvd))
    for (const auto& [t, f] : readPvd(pvd)) known.emplace(f, t);
  std::vector<std::pair<double, std::string>> out;
  const std::string prefix = caseName + "_";
  for (const auto& e : fs::directory_iterator(vtkDir)) {
    const std::string f = e.path().filename().string();
    if (!e.is_regular_file() || f.size() <= prefix.size() + 4 || f.rfind(prefix, 0) != 0 ||
        f.substr(f.size() - 4) != ".vtp")
      continue;
    const std::string n = f.substr(prefix.size(), f.size() - prefix.size() - 4);
    if (n.find_first_not_of("0123456789-") != std::string::npos) continue;
    const auto it = known.find(f);
    if (it == known.end()) {
      std::cerr << "Warning: " << (vtkDir / f).string()
                << ": no time folder and no entry in the old .pvd give its time; left out of the series\n";
      continue;
    }
    out.emplace_back(it->second, f);
  }
  std::sort(out.begin(), out.end());
  return out;
}

int particlesToVTK(const ArgList& args) {
  const CaseDirectory cd(args.caseDir());
  const std::vector<TimeEntry> all = cd.times();
  if (all.empty())
    throw FatalError("particlesToVTK: no time folders with particles.h5 in case '" + cd.root().string() +
                     "'" +
                     (cd.processorDirs().empty() ? "" : " (it is decomposed: run reconstructCase first)"));
  const std::vector<TimeEntry> sel = selectedTimes(args, cd);
  const std::map<std::string, std::string> names = vtpNames(cd, all);
  const std::string caseName = cd.caseName();
  const fs::path vtkDir = cd.root() / "VTK";
  fs::create_directories(vtkDir);

  std::map<std::string, double> known;
  for (const auto& t : all) known[names.at(t.name)] = t.value;
  for (const auto& t : sel) {
    const fs::path h5 = cd.timePath(t.name) / "particles.h5";
    std::cout << "Time = " << t.name << "\n    Reading " << h5.string() << std::endl;
    const ParticleStore ps = readParticleFile(h5);
    const fs::path vtp = vtkDir / names.at(t.name);
    writeVtp(vtp, ps);
    std::cout << "    Writing " << vtp.string() << " (" << ps.size() << " particles)" << std::endl;
  }
  const auto list = series(vtkDir, caseName, known);
  const fs::path pvd = vtkDir / (caseName + ".pvd");
  writePvd(pvd, list);
  std::cout << "Writing " << pvd.string() << " (" << list.size() << " files)\n\nEnd\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sph::runProgram([&] {
    sph::ArgList args(
        "particlesToVTK",
        "Converts the time folders' particles.h5 to VTK/<case>_<n>.vtp and writes the ParaView\n"
        "series VTK/<case>.pvd of every .vtp there.");
    args.addTimeOptions();
    if (!args.parse(argc, argv)) return 0;
    return particlesToVTK(args);
  });
}
