// A tank moved as a rigid body, solved in its frame: the fluid (only) feels -a_tank(t), the
// harmonic sway's acceleration is -A omega^2 sin(omega t) once ramped in, and bad input names
// the key.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Dictionary.hpp"
#include "motion/TankMotion.hpp"
#include "sph/CellList.hpp"

namespace sph {
namespace {

std::unique_ptr<TankMotion> motion(const std::string& body, int dim = 2) {
  return TankMotion::read(Dictionary::parse("tankMotion { " + body + " }", "motionProperties"), dim);
}

TEST(TankMotion, HarmonicSwayAccelerationAfterTheRamp) {
  const auto m = motion("type oscillatingLinear; amplitude (0.03 0 0); omega 4; rampTime 2;");
  for (double t : {2.0, 2.3, 5.1}) {
    const Vec3 a = m->acceleration(t);
    EXPECT_NEAR(a.x(), -0.03 * 16 * std::sin(4 * t), 1e-12) << t;
    EXPECT_EQ(a.y(), 0.0);
    EXPECT_EQ(a.z(), 0.0);
  }
  EXPECT_EQ(m->acceleration(0.0).x(), 0.0);                        // from rest
  EXPECT_LT(std::abs(m->acceleration(0.5).x()), 0.03 * 16 * 0.5);  // ramping
  EXPECT_NE(m->describe().find("period 1.5708 s"), std::string::npos) << m->describe();
}

TEST(TankMotion, AddsTheFictitiousForceToFluidOnly) {
  const auto m = motion("type oscillatingLinear; amplitude (0.02 0 0.01); omega 3;");
  ParticleStore ps;
  ps.dimension = 2;
  ps.push_back(0.1, 0, 0.1, 0, 0, 0, 1000, 0, 0.1, 0, ParticleType::fluid, 0);
  ps.push_back(0.0, 0, 0.0, 0, 0, 0, 1000, 0, 0.1, 1, ParticleType::wall, 0);
  CellList cells;
  cells.build(ps, 2, 0.1);
  Rates rates;
  rates.resize(ps.size());
  for (auto* v : {&rates.ax, &rates.ay, &rates.az}) std::fill(v->begin(), v->end(), real(0));
  const double t = 0.4;
  m->add(ps, cells, rates, t);
  const Vec3 a = m->acceleration(t);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const bool fluid = ps.type[i] == 0;
    EXPECT_NEAR(rates.ax[i], fluid ? -a.x() : 0.0, 1e-6);
    EXPECT_NEAR(rates.az[i], fluid ? -a.z() : 0.0, 1e-6);
    EXPECT_EQ(rates.ay[i], real(0));
  }
}

TEST(TankMotion, BadInputNamesTheKey) {
  auto message = [](const std::string& body, int dim) {
    try {
      motion(body, dim);
    } catch (const FatalError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string m = message("type roll; amplitude (0.1 0 0); omega 1;", 2);
  EXPECT_NE(m.find("valid: oscillatingLinear"), std::string::npos) << m;
  m = message("type oscillatingLinear; amplitude (0 0.1 0); omega 1;", 2);
  EXPECT_NE(m.find("amplitude"), std::string::npos) << m;
  EXPECT_NE(m.find("x-z plane"), std::string::npos) << m;
  m = message("type oscillatingLinear; amplitude (0.1 0 0); omega -1;", 3);
  EXPECT_NE(m.find("omega"), std::string::npos) << m;
  m = message("type oscillatingLinear; amplitude (0.1 0 0);", 3);
  EXPECT_NE(m.find("omega"), std::string::npos) << m;
}

}  // namespace
}  // namespace sph
