// A tank moved as a rigid body, solved in its frame: the fluid (only) feels -a_tank(t), the
// harmonic sway's acceleration is -A omega^2 sin(omega t) once ramped in, the modified DBC
// extrapolates the wall pressure with g - a_tank, and bad input names the key.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Dictionary.hpp"
#include "motion/TankMotion.hpp"
#include "sph/CellList.hpp"
#include "sph/Scheme.hpp"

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

// Fluid at rest in a frame accelerating at a = (-A, 0, 0), no gravity: the fluid feels +A
// along x, so p = p0 + rho0 A x. Eq. 13's extrapolation to the wall layers at x < 0 must use
// the body force g - a, giving p0 + rho0 A x_b there; with g alone the Shepard part is the
// fluid's mean pressure, rho0 A (1 to 2 dx) too high (the wall 75 Pa high here).
TEST(TankMotion, ModifiedDbcExtrapolatesWithTheFramesBodyForce) {
  const auto m = motion("type oscillatingLinear; amplitude (0.1 0 0); omega 10; rampTime 0;");
  const double t = M_PI / 20, A = -m->acceleration(t).x();  // sin(omega t) = 1: a_tank = -A
  ASSERT_NEAR(A, 10.0, 1e-9);
  const double dx = 0.01, p0 = 1000, rho0 = 1000;
  SchemeSettings s;
  s.dimension = 2;
  s.dx = dx;
  s.c0 = 20;
  s.gravity = {0, 0, 0};
  const TaitEOS eos(rho0, s.c0, s.gamma);
  ParticleStore ps;
  ps.dimension = 2;
  ps.dx = dx;
  std::uint64_t id = 0;
  for (int k = 0; k < 30; ++k)
    for (int i = -3; i < 30; ++i) {
      const double x = (i + 0.5) * dx, z = (k + 0.5) * dx;
      // Walls too at the state they hold at rest (Eq. 13's own part, 1 - beta, is their EOS).
      ps.push_back(x, 0, z, 0, 0, 0, real(eos.density(p0 + rho0 * A * x)), 0, real(rho0 * dx * dx), id++,
                   i < 0 ? ParticleType::wall : ParticleType::fluid, 0);
    }
  auto scheme = Scheme::create(s);
  scheme->addForceTerm(m.get());
  scheme->evaluateForces(ps, t);
  int checked = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.type[i] != 0 && ps.z[i] > 0.1 && ps.z[i] < 0.2 && ps.x[i] > -dx) {  // first layer, mid-height
      EXPECT_NEAR(ps.p[i], p0 + rho0 * A * ps.x[i], 10.0) << "wall particle at x = " << ps.x[i];
      ++checked;
    }
  EXPECT_EQ(checked, 10);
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
