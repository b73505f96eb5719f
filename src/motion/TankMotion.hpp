#pragma once
// A tank moving as a rigid body (constant/motionProperties, `tankMotion { type ...; }`), run
// in the tank's frame: its walls stay put in the particle data, and the fluid feels the
// fictitious force -a_tank(t) per unit mass (a non-inertial frame without rotation: Newton's
// second law in a translating frame). One term per force evaluation, no pair loop; positions
// and velocities written are those in the tank's frame.
//
//   tankMotion
//   {
//       type        oscillatingLinear;   // sway / surge / heave
//       amplitude   (0.05 0 0);          // [m]
//       omega       4.77;                // [rad/s]
//       rampTime    2;                   // [s] (halfCosine ramp of the acceleration)
//   }
#include <memory>
#include <string>

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "core/Types.hpp"
#include "sph/ForceTerm.hpp"

namespace sph {

class TankMotion : public ForceTerm {
 public:
  using Selector = Registry<TankMotion, const Dictionary&, int>;
  ~TankMotion() override = default;
  // The tank's acceleration in the inertial frame at time t [m/s^2].
  virtual Vec3 acceleration(double t) const = 0;
  // One line for the log.
  virtual std::string describe() const = 0;
  // Adds -a_tank(t) to every owned fluid particle's acceleration.
  void add(const ParticleStore& ps, const CellList& cells, Rates& rates, double t) override;
  Vec3 frameAcceleration(double t) const override {
    Vec3 a = acceleration(t);
    if (dimension_ == 2) a.y() = 0;
    return a;
  }
  // The motion of `tankMotion` in constant/motionProperties (dimension 2: x-z plane).
  static std::unique_ptr<TankMotion> read(const Dictionary& motionProperties, int dimension);

 protected:
  int dimension_ = 3;
};

}  // namespace sph
