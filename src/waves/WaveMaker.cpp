#include "waves/WaveMaker.hpp"

#include <filesystem>
#include <iomanip>
#include <sstream>

namespace sph {

std::vector<std::unique_ptr<WaveMaker>> WaveMaker::readAll(const Dictionary& wp,
                                                           const WaveMakerContext& ctx) {
  std::vector<std::unique_ptr<WaveMaker>> all;
  if (!wp.found("waveMakers")) return all;
  if (!wp.isDict("waveMakers"))
    wp.error("waveMakers", "expected a dictionary of wave makers { NAME { type piston; ... } }");
  const Dictionary& d = wp.subDict("waveMakers");
  for (const std::string& key : d.keys()) {
    if (!d.isDict(key)) d.error(key, "expected a wave maker dictionary { type piston; ... }");
    const Dictionary& e = d.subDict(key);
    const std::string type = e.getWord("type");
    if (!Selector::instance().has(type))
      e.error("type", "Unknown wave maker '" + type + "'; valid: " + joinNames(Selector::instance().names()));
    all.push_back(Selector::instance().create(type, "wave maker", key, e, ctx));
  }
  return all;
}

std::string WaveMaker::stateFileText(const std::vector<std::unique_ptr<WaveMaker>>& all, double time) {
  std::ostringstream os;
  os << std::setprecision(17);
  os << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
     << "    object      waveMakers;\n}\n\ntime " << time << ";\n";
  for (const auto& w : all) os << w->name() << "\n{\n" << w->stateText() << "}\n";
  return os.str();
}

void WaveMaker::readStateFile(const std::vector<std::unique_ptr<WaveMaker>>& all,
                              const std::string& timeDir) {
  const auto f = std::filesystem::path(timeDir) / waveMakerStateFile;
  if (all.empty() || !std::filesystem::exists(f)) return;
  const Dictionary d = Dictionary::read(f);
  for (const auto& w : all)
    if (d.isDict(w->name())) w->readState(d.subDict(w->name()));
}

}  // namespace sph
