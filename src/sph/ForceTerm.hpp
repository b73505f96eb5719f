#pragma once
// A further term of the momentum equation that a model adds after the pair loops of each
// force evaluation (run-time chosen, called once per evaluation: the sponge layer of Eq.
// 17-18, the fictitious force of a moving tank's frame). `t` is the time the evaluation
// stands for (the step's start, or its middle for the symplectic scheme's second). It sees the sorted store
// (owned particles, then ghosts with their owners' current state) and the cell list, and adds to the
// accelerations of owned fluid particles.
#include "core/Types.hpp"
#include "particles/ParticleStore.hpp"
#include "sph/CellList.hpp"
#include "sph/ForceModel.hpp"

namespace sph {

class ForceTerm {
 public:
  virtual ~ForceTerm() = default;
  virtual void add(const ParticleStore& ps, const CellList& cells, Rates& rates, double t) = 0;
  // The acceleration of the frame the case is solved in, if this term is that frame's
  // fictitious force: the pair loops then take g - a as the body force where they extrapolate
  // hydrostatics (the modified DBC's Eq. 13, Fourtakas's hydrostatic density).
  virtual Vec3 frameAcceleration(double) const { return Vec3::Zero(); }
};

}  // namespace sph
