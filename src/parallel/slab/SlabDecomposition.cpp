// Slabs along x (the paper's §3: the wave direction), cut so that each holds an equal share
// of the weight. `direction y;` (or z) cuts along another axis, e.g. across a wave maker's
// plates, or for a basin laid along y.
#include "parallel/DecompositionMethod.hpp"

namespace sph {

class SlabDecomposition final : public DecompositionMethod {
 public:
  explicit SlabDecomposition(const Dictionary& d)
      : dict_(d), axis_(d.getChoiceOr("direction", {"x", "y", "z"}, "x")[0] - 'x') {}
  std::vector<Box> cut(const ParticleStore& ps, const std::vector<double>& w, int nParts, int dim,
                       const Communicator& comm) const override {
    std::vector<Box> boxes(static_cast<std::size_t>(nParts));
    if (dim == 2 && axis_ == 1)
      dict_.error("direction", "a 2D case lies in the x-z plane: expected x or z, got y");
    const Box all;
    for (int k = 1; k < nParts; ++k) {
      const double x = weightedCut(ps, w, all, axis_, double(k) / nParts, dim, comm);
      boxes[std::size_t(k - 1)].upper[axis_] = x;
      boxes[std::size_t(k)].lower[axis_] = x;
    }
    return boxes;
  }

 private:
  Dictionary dict_;
  int axis_;
};

SPH_REGISTER(DecompositionMethod, SlabDecomposition, "slab");

}  // namespace sph
