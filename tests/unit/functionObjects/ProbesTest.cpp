// probes: Shepard-normalised SPH interpolation from fluid (DESIGN §7) and the OpenFOAM probes
// file layout (DESIGN §3), read back.
#include "functionObjects/probes/Probes.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "../core/TempCase.hpp"
#include "LatticeBlock.hpp"
#include "sph/kernels/WendlandC2.hpp"

using namespace sph;
using sph::test::addBlock;
using sph::test::TempCase;

namespace {

FunctionObjectContext context(const TempCase& tc, int dim, double h) {
  FunctionObjectContext ctx;
  ctx.caseRoot = tc.dir();
  ctx.startTimeName = "0";
  ctx.h = h;
  ctx.dimension = dim;
  return ctx;
}

Dictionary probesDict(const std::string& locations, const std::string& fields = "(p U)") {
  return Dictionary::parse("type probes; fields " + fields + "; probeLocations (" + locations + ");");
}

std::vector<std::string> readLines(const std::filesystem::path& file) {
  std::ifstream is(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(is, l);) lines.push_back(l);
  return lines;
}

}  // namespace

// p = a + b z (hydrostatic-like) on a lattice: inside the fluid the Shepard sum reproduces a
// linear field up to the lattice's first kernel moment, measured below 1e-4 b dx (2D) at
// h = 1.5 dx; tolerance 1e-3 b dx.
TEST(Probes, LinearPressureInsideALattice2D) {
  TempCase tc;
  const double dx = 0.01, a = 500, b = -9810;
  ParticleStore ps;
  addBlock(ps, {0, 0, 0}, {1, 0, 0.6}, dx, 2);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = a + b * ps.z[i];
  const std::vector<Vec3> pts = {{0.5, 0, 0.3}, {0.2345, 0, 0.1567}, {0.7071, 0.3, 0.4142}, {0.333, 0, 0.05}};
  Probes probes("probes", probesDict("(0.5 0 0.3) (0.2345 0 0.1567) (0.7071 0.3 0.4142) (0.333 0 0.05)"),
                context(tc, 2, 1.5 * dx));
  probes.interpolate(ps);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_NEAR(probes.p(k), a + b * pts[k].z(), 1e-3 * std::abs(b) * dx) << "probe " << k;
    EXPECT_NEAR(probes.shepardSum(k), 1.0, 0.01) << "probe " << k;  // full support: sum V W ~ 1
  }
}

TEST(Probes, LinearPressureInsideALattice3D) {
  TempCase tc;
  const double dx = 0.02, a = -100, b = 2000;
  ParticleStore ps;
  addBlock(ps, {0, 0, 0}, {0.4, 0.4, 0.4}, dx, 3);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = a + b * (ps.z[i] + 0.5 * ps.x[i] - 0.25 * ps.y[i]);
  Probes probes("probes", probesDict("(0.2 0.2 0.2) (0.1234 0.2345 0.3012)"), context(tc, 3, 1.5 * dx));
  probes.interpolate(ps);
  const auto exact = [&](const Vec3& r) { return a + b * (r.z() + 0.5 * r.x() - 0.25 * r.y()); };
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_NEAR(probes.p(k), exact(probes.locations()[k]), 1e-3 * std::abs(b) * dx) << "probe " << k;
}

// On the face of a block (as a pressure sensor on a wall face) the one-sided Shepard sum reads
// the field at the centroid of the kernel's half support, d = 4 int_0^2h r^2 W dr inside (2D),
// = 0.5 h for Wendland C2; the lattice adds a few % of h.
TEST(Probes, OneSidedSupportAtAFaceReadsTheHalfKernelCentroid) {
  TempCase tc;
  const double dx = 0.01, h = 1.5 * dx, c = 1e4, L = 1.0;
  ParticleStore ps;
  addBlock(ps, {0, 0, 0}, {L, 0, 0.6}, dx, 2);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = c * (L - ps.x[i]);  // grows into the fluid
  const WendlandC2<2> w(h);
  double d = 0;  // Simpson's rule
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double r = 2 * h * i / n;
    d += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * r * r * w.W(r);
  }
  d *= 4 * (2 * h / n) / 3;
  EXPECT_NEAR(d / h, 0.5, 1e-3);
  Probes probes("probes", probesDict("(1 0 0.3)"), context(tc, 2, h));
  probes.interpolate(ps);
  EXPECT_NEAR(probes.p(0), c * d, c * 0.05 * h);
  EXPECT_NEAR(probes.shepardSum(0), 0.5, 0.05);
}

TEST(Probes, UniformFlowExactlyAndWallsIgnored) {
  TempCase tc;
  const double dx = 0.01;
  ParticleStore ps;
  addBlock(ps, {0, 0, 0}, {0.5, 0, 0.5}, dx, 2);
  const std::size_t nFluid = ps.size();
  for (std::size_t i = 0; i < nFluid; ++i) ps.vx[i] = 1.25, ps.vz[i] = -0.5, ps.p[i] = 42;
  // A wall below with other values must not contribute.
  addBlock(ps, {0, 0, -0.03}, {0.5, 0, 0}, dx, 2, nullptr, ParticleType::wall);
  for (std::size_t i = nFluid; i < ps.size(); ++i) ps.vx[i] = 7, ps.p[i] = 1e6;
  Probes probes("probes", probesDict("(0.25 0 0.25) (0.1 0 0.0) (0.4 0 0.499)"), context(tc, 2, 1.5 * dx));
  probes.interpolate(ps);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(probes.U(k).x(), 1.25, 1e-12);
    EXPECT_NEAR(probes.U(k).y(), 0.0, 1e-12);
    EXPECT_NEAR(probes.U(k).z(), -0.5, 1e-12);
    EXPECT_NEAR(probes.p(k), 42, 1e-10);
  }
}

TEST(Probes, NoFluidInSupportWritesZero) {
  TempCase tc;
  const double dx = 0.01;
  ParticleStore ps;
  addBlock(ps, {0, 0, 0}, {0.5, 0, 0.5}, dx, 2);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = 100, ps.vx[i] = 1;
  // Probe 0 is 0.025 above the top particles (2h = 0.03), probe 1 far away.
  Probes probes("probes", probesDict("(0.25 0 0.52) (2 0 2)"), context(tc, 2, 1.5 * dx));
  probes.interpolate(ps);
  EXPECT_GT(probes.shepardSum(0), 0.0);
  EXPECT_NEAR(probes.p(0), 100, 1e-10);
  EXPECT_EQ(probes.shepardSum(1), 0.0);
  EXPECT_EQ(probes.p(1), 0.0);
  EXPECT_EQ(probes.U(1), Vec3::Zero());
}
