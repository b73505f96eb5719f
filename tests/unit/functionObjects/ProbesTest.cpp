// probes: Shepard-normalised SPH interpolation from fluid (DESIGN §7) and the OpenFOAM probes
// file layout (DESIGN §3), read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <numbers>
#include <regex>
#include <sstream>

#include "../core/TempCase.hpp"
#include "LatticeBlock.hpp"
#include "functionObjects/probes/Probes.hpp"
#include "sph/kernels/WendlandC2.hpp"

using namespace sph;
using sph::test::addBlock;
using sph::test::context;
using sph::test::TempCase;

namespace {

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
// linear field up to the lattice's first kernel moment: at h = 1.5 dx measured at most
// 1.1e-3 b dx (2D) and 3e-4 b dx (3D) over 50 off-lattice points; tolerance 2e-3 b dx.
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
    EXPECT_NEAR(probes.p(k), a + b * pts[k].z(), 2e-3 * std::abs(b) * dx) << "probe " << k;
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
    EXPECT_NEAR(probes.p(k), exact(probes.locations()[k]), 2e-3 * std::abs(b) * dx) << "probe " << k;
}

// On the face of a block (as a pressure sensor on a wall face) the one-sided Shepard sum reads
// the field at the centroid of the kernel's half support, d = 4 int_0^2h r^2 W dr inside (2D),
// = 4h/(3 pi) = 0.42 h for Wendland C2; the lattice adds 0.034 h at h = 1.5 dx (measured).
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
  EXPECT_NEAR(d / h, 4 / (3 * std::numbers::pi), 1e-9);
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

// Through controlDict's functions (readAll) and step(): the files follow OpenFOAM's probes
// layout, rows are sampled every writeInterval and flushed while the object lives.
TEST(Probes, FilesInOpenFoamProbesLayout) {
  TempCase tc;
  const double dx = 0.01;
  ParticleStore ps;
  addBlock(ps, {0, 0, 0}, {0.5, 0, 0.5}, dx, 2);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = 1000 * (0.5 - ps.z[i]), ps.vx[i] = 0.5;
  const Dictionary control = Dictionary::parse(
      "functions\n{\n  wallPressure\n  {\n    type probes;\n    fields (p U);\n"
      "    probeLocations ((0.5 0 0.003) (0.5 0 0.015) (0.25 0 0.25));\n    writeInterval 0.001;\n  }\n}\n");
  auto all = FunctionObject::readAll(control, context(tc, 2, 1.5 * dx));
  ASSERT_EQ(all.size(), 1u);
  const auto* probes = dynamic_cast<const Probes*>(all[0].get());
  ASSERT_NE(probes, nullptr);
  // Steps every 0.5 ms, writeInterval 1 ms: the first call samples, then each step past k ms.
  const std::vector<double> sampled = {0.0005, 0.001, 0.002, 0.003, 0.004, 0.005};
  std::vector<std::vector<double>> expectP;
  for (int k = 1; k <= 10; ++k) {
    const double t = 0.0005 * k;
    for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] += 1;  // changes every step
    all[0]->step(ps, t);
    if (std::any_of(sampled.begin(), sampled.end(), [&](double s) { return std::abs(s - t) < 1e-12; }))
      expectP.push_back({probes->p(0), probes->p(1), probes->p(2)});
  }
  ASSERT_EQ(expectP.size(), sampled.size());
  EXPECT_NEAR(expectP.back()[2], 1000 * 0.25 + 10, 0.01);  // p of the last sample (10 steps)

  const auto dir = tc.dir() / "postProcessing" / "wallPressure" / "0";
  for (const char* field : {"p", "U"}) {
    const bool isP = field[0] == 'p';
    const auto lines = readLines(dir / (isP ? "p.dat" : "U.dat"));  // read before finish(): flushed
    ASSERT_EQ(lines.size(), 3 + 1 + sampled.size()) << field;
    const std::regex probeLine(R"(# Probe (\d+) \((\S+) (\S+) (\S+)\))");
    for (std::size_t k = 0; k < 3; ++k) {
      std::smatch m;
      ASSERT_TRUE(std::regex_match(lines[k], m, probeLine)) << lines[k];
      EXPECT_EQ(std::stoul(m[1]), k);
      for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(std::stod(m[c + 2]), probes->locations()[k][c]);
    }
    std::istringstream cols(lines[3]);
    std::vector<std::string> words{std::istream_iterator<std::string>(cols), {}};
    EXPECT_EQ(words, (std::vector<std::string>{"#", "Time", "0", "1", "2"})) << lines[3];
    for (std::size_t r = 0; r < sampled.size(); ++r) {
      std::string row = lines[4 + r];
      ASSERT_NE(row[0], '#');
      if (!isP) {  // (ux uy uz) per probe
        EXPECT_EQ(std::count(row.begin(), row.end(), '('), 3) << row;
        std::replace(row.begin(), row.end(), '(', ' ');
        std::replace(row.begin(), row.end(), ')', ' ');
      }
      std::istringstream is(row);
      std::vector<double> v{std::istream_iterator<double>(is), {}};
      ASSERT_EQ(v.size(), isP ? 4u : 10u) << row;
      EXPECT_NEAR(v[0], sampled[r], 1e-12);
      for (std::size_t k = 0; k < 3; ++k) {
        if (isP)
          EXPECT_NEAR(v[1 + k], expectP[r][k], 1e-7 * std::abs(expectP[r][k])) << row;
        else
          EXPECT_NEAR(v[1 + 3 * k], 0.5, 1e-12) << row;
      }
    }
  }
  all[0]->finish();
}

TEST(Probes, UnknownFieldListsValid) {
  TempCase tc;
  try {
    Probes("probes", probesDict("(0 0 0)", "(p T)"), context(tc, 2, 0.01));
    FAIL() << "expected an error";
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("Unknown field 'T'; valid: p U"), std::string::npos) << e.what();
  }
}
