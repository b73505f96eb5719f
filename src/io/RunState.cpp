#include "io/RunState.hpp"

#include <iomanip>
#include <sstream>

#include "core/Dictionary.hpp"

namespace sph {

std::string runStateText(const RunState& s, const std::string& timeName) {
  std::ostringstream os;
  os << std::setprecision(17);
  os << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
     << "    location    \"" << timeName << "/uniform\";\n    object      time;\n}\n\n";
  os << "value           " << s.time << ";\n";
  os << "name            \"" << timeName << "\";\n";
  os << "index           " << s.timeIndex << ";\n";
  os << "deltaT          " << s.deltaT << ";\n";
  os << "Hmax            " << s.Hmax << ";\n";
  os << "domainMin       (" << s.domainMin.x() << ' ' << s.domainMin.y() << ' ' << s.domainMin.z() << ");\n";
  os << "domainMax       (" << s.domainMax.x() << ' ' << s.domainMax.y() << ' ' << s.domainMax.z() << ");\n";
  os << "removedParticles " << s.removedParticles << ";\n";
  return os.str();
}

std::optional<RunState> readRunState(const std::filesystem::path& timeDir) {
  const auto f = timeDir / runStateFile;
  if (!std::filesystem::exists(f)) return std::nullopt;
  const Dictionary d = Dictionary::read(f);
  RunState s;
  s.time = d.getScalar("value");
  s.timeIndex = d.getLabelOr("index", 0);
  s.deltaT = d.getScalarOr("deltaT", 0.0);
  s.Hmax = d.getScalarOr("Hmax", 0.0);
  s.domainMin = d.getVector("domainMin");
  s.domainMax = d.getVector("domainMax");
  s.removedParticles = std::uint64_t(d.getLabelOr("removedParticles", 0));
  d.getWordOr("name", "");
  return s;
}

}  // namespace sph
