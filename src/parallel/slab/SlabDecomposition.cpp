// Slabs along x (the paper's §3: the wave direction), cut so that each holds an equal share
// of the weight.
#include "parallel/DecompositionMethod.hpp"

namespace sph {

class SlabDecomposition final : public DecompositionMethod {
 public:
  explicit SlabDecomposition(const Dictionary&) {}
  std::vector<Box> cut(const ParticleStore& ps, const std::vector<double>& w, int nParts, int dim,
                       const Communicator& comm) const override {
    std::vector<Box> boxes(static_cast<std::size_t>(nParts));
    const Box all;
    for (int k = 1; k < nParts; ++k) {
      const double x = weightedCut(ps, w, all, 0, double(k) / nParts, dim, comm);
      boxes[std::size_t(k - 1)].upper[0] = x;
      boxes[std::size_t(k)].lower[0] = x;
    }
    return boxes;
  }
};

SPH_REGISTER(DecompositionMethod, SlabDecomposition, "slab");

}  // namespace sph
