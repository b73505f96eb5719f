#include "boundary/Periodicity.hpp"

#include <cmath>

namespace sph {

void Periodicity::wrap(double& x, double& y, double& z) const {
  double* p[3] = {&x, &y, &z};
  for (int d = 0; d < 3; ++d) {
    if (!on[std::size_t(d)]) continue;
    const double L = upper[d] - lower[d];
    double& v = *p[d];
    if (v < lower[d] || v >= upper[d]) {
      v -= std::floor((v - lower[d]) / L) * L;
      if (v >= upper[d]) v = lower[d];  // round-off at the face
    }
  }
}

std::vector<Vec3> Periodicity::shifts() const {
  std::vector<Vec3> out{Vec3::Zero()};
  for (int d = 0; d < 3; ++d) {
    if (!on[std::size_t(d)]) continue;
    const double L = upper[d] - lower[d];
    const std::size_t n = out.size();
    for (const double s : {-L, L})
      for (std::size_t k = 0; k < n; ++k) {
        Vec3 v = out[k];
        v[d] += s;
        out.push_back(v);
      }
  }
  return out;
}

Periodicity readPeriodicity(const Dictionary& d, int dimension, const Vec3& lo, const Vec3& hi) {
  Periodicity p;
  p.lower = lo;
  p.upper = hi;
  if (!d.found("periodic")) return p;
  const std::vector<std::string> valid =
      dimension == 2 ? std::vector<std::string>{"x"} : std::vector<std::string>{"x", "y"};
  for (const std::string& w : d.getWordList("periodic")) {
    const int k = w == "x" ? 0 : w == "y" ? 1 : -1;
    if (k < 0 || (dimension == 2 && k == 1))
      d.error("periodic", "Unknown periodic direction '" + w + "'; valid: " + joinNames(valid));
    if (!(hi[k] > lo[k]))
      d.error("periodic", "periodic " + w + " needs a domain box with max > min in " + w +
                              " (system/setupDict domain { min; max; })");
    p.on[std::size_t(k)] = true;
  }
  return p;
}

}  // namespace sph
