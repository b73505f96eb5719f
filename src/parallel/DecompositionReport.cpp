#include "parallel/DecompositionReport.hpp"

#include <algorithm>
#include <iomanip>

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "parallel/ParticlePacking.hpp"
#include "sph/SchemeSettings.hpp"

namespace sph {

std::vector<int> ownersOf(const ParticleStore& ps, const Subdomains& sub) {
  std::vector<int> owner(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    owner[i] = sub.owner(ps.x[i], ps.y[i], ps.z[i]);
    if (owner[i] < 0)
      throw FatalError("Particle id " + std::to_string(ps.id[i]) + " lies in no subdomain box");
  }
  return owner;
}

double haloWidthEstimate(const CaseDirectory& cd, const ParticleStore& ps) {
  const SchemeSettings defaults;
  double skin = defaults.neighbourSkin, hCoef = defaults.hCoef;
  const auto f = cd.constant("sphProperties");
  if (std::filesystem::exists(f)) {
    const Dictionary d = Dictionary::read(f);
    skin = d.getScalarOr("neighbourSkin", skin);
    hCoef = d.getScalarOr("hCoef", hCoef);
  }
  const double h = ps.dx > 0 ? hCoef * ps.dx : ps.h;  // the solver: h = hCoef dx (sphProperties)
  return 2 * h * (1 + skin);
}

void printDecompositionReport(std::ostream& os, const ParticleStore& ps, const Subdomains& sub,
                              const std::vector<int>& owner, double width) {
  const std::size_t P = std::size_t(sub.size());
  std::vector<std::size_t> fluid(P, 0), boundary(P, 0), halo(P, 0);
  const double w2 = width * width;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto r = std::size_t(owner[i]);
    (ps.type[i] == 0 ? fluid : boundary)[r] += 1;
    for (std::size_t q = 0; q < P; ++q)
      if (q != r && sub.boxes[q].distance2(ps.x[i], ps.y[i], ps.z[i], sub.dimension) < w2) ++halo[q];
  }
  const double mean = double(ps.size()) / double(P);
  const std::size_t rb = recordBytes(ps);
  os << "  halo width " << width << " m (2h + skin); per subdomain:\n"
     << "  " << std::setw(10) << "subdomain" << std::setw(12) << "particles" << std::setw(10) << "fluid"
     << std::setw(10) << "boundary" << std::setw(9) << "load" << std::setw(10) << "halo" << std::setw(14)
     << "halo MB/step"
     << "\n";
  for (std::size_t r = 0; r < P; ++r) {
    const std::size_t n = fluid[r] + boundary[r];
    // Per step: 2 evaluations x (kinematics 3 doubles + 4 reals, pressure 2 reals) per ghost.
    const double mb = 2.0 * double(halo[r]) * (3 * sizeof(double) + 6 * sizeof(real)) / 1e6;
    os << "  " << std::setw(10) << r << std::setw(12) << n << std::setw(10) << fluid[r] << std::setw(10)
       << boundary[r] << std::setw(8) << std::fixed << std::setprecision(1)
       << 100.0 * double(n) / mean / double(P) << "%" << std::setw(10) << halo[r] << std::setw(14)
       << std::setprecision(3) << mb << std::defaultfloat << "\n";
  }
  os << "  whole-particle record " << rb << " bytes (migration, new ghosts)\n";
}

}  // namespace sph
