#pragma once
// Methods that cut space into subdomain boxes (system/decomposeParDict's `method`, run-time
// selected): slab (cuts along x, the paper's §3) and rcb (recursive coordinate bisection).
// A method sees this process's particles and places cuts by global reductions, so the same
// code serves decomposeCase (one process holding all) and re-balancing inside a parallel run.
//
// decomposeParDict:
//   numberOfSubdomains 4;
//   method      slab;          // slab | rcb
//   direction   x;             // slab: the axis it cuts along, x | y | z
//   balance     particles;     // particles | work (fluid counts 1, boundary particles 0.4)
//   rebalanceThreshold 1.2;    // wcsphSolver re-cuts when max/mean particles exceeds it (0: never)
#include <memory>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Subdomains.hpp"
#include "particles/ParticleStore.hpp"

namespace sph {

class DecompositionMethod {
 public:
  using Selector = Registry<DecompositionMethod, const Dictionary&>;
  virtual ~DecompositionMethod() = default;
  // Boxes for nParts subdomains from the owned particles of every process (weights per
  // particle, in store order).
  virtual std::vector<Box> cut(const ParticleStore& ps, const std::vector<double>& weights, int nParts,
                               int dimension, const Communicator& comm) const = 0;
  static std::unique_ptr<DecompositionMethod> create(const Dictionary& decomposeParDict);
};

// What decomposeParDict asks for.
struct DecompositionSettings {
  int numberOfSubdomains = 1;
  std::string method = "slab";
  bool balanceWork = false;
  double rebalanceThreshold = 1.2;
  static DecompositionSettings read(const Dictionary& d);
};

// Particle weights for the balance: 1 each, or the estimated work (fluid 1, boundary 0.4).
std::vector<double> balanceWeights(const ParticleStore& ps, bool work);

// The boxes of a full decomposition, with their method's name.
Subdomains decompose(const Dictionary& decomposeParDict, const ParticleStore& ps, int dimension,
                     const Communicator& comm);

// The coordinate along `axis` that puts the fraction `f` of the weight of the particles inside
// `box` below it (global over processes; resolution 2^-24 of the particles' extent).
double weightedCut(const ParticleStore& ps, const std::vector<double>& w, const Box& box, int axis, double f,
                   int dimension, const Communicator& comm);

}  // namespace sph
