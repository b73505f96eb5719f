#include "parallel/Subdomains.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "core/Dictionary.hpp"
#include "core/Error.hpp"

namespace sph {

double Box::distance2(double x, double y, double z, int dim) const {
  const double p[3] = {x, y, z};
  double d2 = 0;
  for (int d = 0; d < 3; ++d) {
    if (dim == 2 && d == 1) continue;
    const double e = std::max({0.0, lower[d] - p[d], p[d] - upper[d]});
    d2 += e * e;
  }
  return d2;
}

int Subdomains::owner(double x, double y, double z) const {
  for (int r = 0; r < size(); ++r)
    if (boxes[std::size_t(r)].contains(x, y, z, dimension)) return r;
  return -1;
}

std::string Subdomains::text() const {
  std::ostringstream os;
  os << std::setprecision(17);
  os << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
     << "    object      decomposition;\n}\n\n";
  os << "method          " << method << ";\n";
  os << "dimension       " << dimension << ";\n";
  os << "numberOfSubdomains " << size() << ";\n";
  auto list = [&](const char* key, bool upper) {
    os << key << "\n(\n";
    for (const Box& b : boxes) {
      const Vec3& v = upper ? b.upper : b.lower;
      os << "    (" << v[0] << ' ' << v[1] << ' ' << v[2] << ")\n";
    }
    os << ");\n";
  };
  list("lower", false);
  list("upper", true);
  return os.str();
}

Subdomains Subdomains::read(const std::filesystem::path& timeDir) {
  const auto file = timeDir / decompositionFile;
  if (!std::filesystem::exists(file))
    throw FatalError("No " + file.string() +
                     ": was this folder written by decomposeCase or wcsphSolver -parallel?");
  const Dictionary d = Dictionary::read(file);
  Subdomains s;
  s.method = d.getWord("method");
  s.dimension = int(d.getLabel("dimension"));
  const auto lo = d.getVectorList("lower"), hi = d.getVectorList("upper");
  const auto n = std::size_t(d.getLabel("numberOfSubdomains"));
  if (lo.size() != n || hi.size() != n)
    d.error("numberOfSubdomains", "lower and upper must list numberOfSubdomains boxes");
  for (std::size_t r = 0; r < n; ++r) s.boxes.push_back(Box{lo[r], hi[r]});
  return s;
}

}  // namespace sph
