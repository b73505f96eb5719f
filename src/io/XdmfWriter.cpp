// XDMF 3 side-cars for the HDF5 particle files (DESIGN §3), so that ParaView opens them directly:
// particles.xmf beside each particles.h5 and <case>/particles.xmf, the temporal collection.
#include <charconv>
#include <sstream>

#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "io/TimeFolderWriter.hpp"
#include "io/XmlText.hpp"

namespace sph {

namespace {

namespace fs = std::filesystem;

struct GridSpec {
  std::string name;
  std::string timeValue;  // text of <Time Value=...>
  std::size_t n = 0;
  std::string h5;         // file as referenced from the .xmf
  int realPrecision = 8;  // bytes per real value
  std::vector<std::string> fields;
};

void dataItem(std::ostream& os, const std::string& ind, const GridSpec& g, const std::string& dataset,
              std::size_t cols, const char* numberType, int precision) {
  os << ind << "<DataItem Dimensions=\"" << g.n;
  if (cols > 1) os << ' ' << cols;
  os << "\" NumberType=\"" << numberType << "\" Precision=\"" << precision << "\" Format=\"HDF\">"
     << xmlEscape(g.h5) << ":/" << xmlEscape(dataset) << "</DataItem>\n";
}

void attribute(std::ostream& os, const std::string& ind, const GridSpec& g, const std::string& name,
               bool vector, const char* numberType, int precision) {
  os << ind << "<Attribute Name=\"" << xmlEscape(name) << "\" AttributeType=\""
     << (vector ? "Vector" : "Scalar") << "\" Center=\"Node\">\n";
  dataItem(os, ind + "  ", g, name, vector ? 3 : 1, numberType, precision);
  os << ind << "</Attribute>\n";
}

void grid(std::ostream& os, const std::string& ind, const GridSpec& g) {
  const std::string in2 = ind + "  ", in3 = ind + "    ";
  os << ind << "<Grid Name=\"" << xmlEscape(g.name) << "\" GridType=\"Uniform\">\n";
  os << in2 << "<Time Value=\"" << g.timeValue << "\"/>\n";
  os << in2 << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << g.n
     << "\" NodesPerElement=\"1\"/>\n";
  os << in2 << "<Geometry GeometryType=\"XYZ\">\n";
  dataItem(os, in3, g, "position", 3, "Float", 8);
  os << in2 << "</Geometry>\n";
  attribute(os, in2, g, "velocity", true, "Float", g.realPrecision);
  for (const char* f : {"density", "pressure", "mass"})
    attribute(os, in2, g, f, false, "Float", g.realPrecision);
  attribute(os, in2, g, "id", false, "UInt", 8);
  attribute(os, in2, g, "type", false, "UChar", 1);
  attribute(os, in2, g, "group", false, "UShort", 2);
  for (const auto& f : g.fields) attribute(os, in2, g, f, false, "Float", g.realPrecision);
  os << ind << "</Grid>\n";
}

const char* header =
    "<?xml version=\"1.0\" ?>\n"
    "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
    "  <Domain>\n";
const char* footer =
    "  </Domain>\n"
    "</Xdmf>\n";

}  // namespace

void writeXdmf(const fs::path& xmf, const std::string& h5Name, const ParticleStore& ps) {
  GridSpec g;
  g.name = "particles";
  g.timeValue = numberText(ps.time);
  g.n = ps.size();
  g.h5 = h5Name;
  g.realPrecision = static_cast<int>(sizeof(real));
  for (const auto& [name, v] : ps.fields()) g.fields.push_back(name);
  std::ostringstream os;
  os << header;
  grid(os, "    ", g);
  os << footer;
  writeFileAtomic(xmf, os.str());
}

void writeTemporalXdmf(const fs::path& caseRoot) {
  const CaseDirectory cd(caseRoot);
  std::ostringstream os;
  os << header;
  os << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const TimeEntry& t : cd.times()) {
    const ParticleFileInfo info = readParticleFileInfo(cd.timePath(t.name) / "particles.h5");
    GridSpec g;
    g.name = "t_" + t.name;
    g.timeValue = t.name;  // the folder's name is a number as the user wrote it
    g.n = info.size;
    g.h5 = t.name + "/particles.h5";
    g.realPrecision = info.realPrecision;
    g.fields = info.fields;
    grid(os, "      ", g);
  }
  os << "    </Grid>\n";
  os << footer;
  writeFileAtomic(caseRoot / "particles.xmf", os.str());
}

}  // namespace sph
