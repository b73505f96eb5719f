// Recursive coordinate bisection (for 3D basins): each box is cut across its particles'
// longest extent, giving its two halves shares of the weight in proportion to the number of
// subdomains each will hold (so any count works, not only powers of two).
#include <algorithm>
#include <cmath>

#include "parallel/DecompositionMethod.hpp"

namespace sph {

class RcbDecomposition final : public DecompositionMethod {
 public:
  explicit RcbDecomposition(const Dictionary&) {}
  std::vector<Box> cut(const ParticleStore& ps, const std::vector<double>& w, int nParts, int dim,
                       const Communicator& comm) const override {
    std::vector<Box> out;
    split(ps, w, Box{}, nParts, dim, comm, out);
    return out;
  }

 private:
  static void split(const ParticleStore& ps, const std::vector<double>& w, const Box& box, int parts, int dim,
                    const Communicator& comm, std::vector<Box>& out) {
    if (parts == 1) {
      out.push_back(box);
      return;
    }
    // Extent of the box's particles per axis (global).
    double ext[6];
    std::fill(ext, ext + 6, -INFINITY);
    for (std::size_t i = 0; i < ps.owned(); ++i) {
      if (!box.contains(ps.x[i], ps.y[i], ps.z[i], dim)) continue;
      const double p[3] = {ps.x[i], ps.y[i], ps.z[i]};
      for (int d = 0; d < 3; ++d) {
        ext[2 * d] = std::max(ext[2 * d], -p[d]);
        ext[2 * d + 1] = std::max(ext[2 * d + 1], p[d]);
      }
    }
    comm.maxAll(ext, 6);
    int axis = 0;
    double best = -1;
    for (int d = 0; d < 3; ++d) {
      if (dim == 2 && d == 1) continue;
      const double span = ext[2 * d + 1] + ext[2 * d];
      if (span > best) best = span, axis = d;
    }
    const int left = parts / 2;
    const double c = weightedCut(ps, w, box, axis, double(left) / parts, dim, comm);
    Box a = box, b = box;
    a.upper[axis] = c;
    b.lower[axis] = c;
    split(ps, w, a, left, dim, comm, out);
    split(ps, w, b, parts - left, dim, comm, out);
  }
};

SPH_REGISTER(DecompositionMethod, RcbDecomposition, "rcb");

}  // namespace sph
