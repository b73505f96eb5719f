// Harmonic translation X(t) = A sin(omega t): a_tank = -r(t) A omega^2 sin(omega t), with r the
// half-cosine ramp over rampTime (it multiplies the acceleration, so the tank starts at rest
// and its velocity and displacement follow by integration).
#include <cmath>
#include <sstream>

#include "motion/TankMotion.hpp"
#include "waves/Ramp.hpp"

namespace sph {

class OscillatingLinear final : public TankMotion {
 public:
  OscillatingLinear(const Dictionary& d, int dimension)
      : amplitude_(d.getVector("amplitude")),
        omega_(d.getScalar("omega")),
        ramp_(waves::Ramp::Type::halfCosine, d.getScalarOr("rampTime", 0.0)) {
    dimension_ = dimension;
    if (!(omega_ > 0)) d.error("omega", "expected an angular frequency > 0 [rad/s]");
    if (dimension == 2 && amplitude_.y() != 0)
      d.error("amplitude", "a 2D case lies in the x-z plane: the y component must be 0");
  }
  Vec3 acceleration(double t) const override {
    return -ramp_.value(t) * omega_ * omega_ * std::sin(omega_ * t) * amplitude_;
  }
  std::string describe() const override {
    std::ostringstream os;
    os << "Tank motion oscillatingLinear: amplitude (" << amplitude_.x() << ' ' << amplitude_.y() << ' '
       << amplitude_.z() << ") m, omega " << omega_ << " rad/s (period " << 2 * M_PI / omega_ << " s), ramp "
       << ramp_.time() << " s; solved in the tank's frame";
    return os.str();
  }

 private:
  Vec3 amplitude_;
  double omega_;
  waves::Ramp ramp_;
};

SPH_REGISTER(TankMotion, OscillatingLinear, "oscillatingLinear");

}  // namespace sph
