// The reflection function object on a synthetic sequence of particle sets: a 2D lattice of
// water whose surface is an incident plus a reflected regular wave; the surface found at the
// gauges by surfaceElevation's method, the analysis written to reflection.dat.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "../core/TempCase.hpp"
#include "LatticeBlock.hpp"
#include "functionObjects/reflection/Reflection.hpp"
#include "waves/Dispersion.hpp"

using namespace sph;
using sph::test::context;
using sph::test::TempCase;

namespace {

constexpr double pi = std::numbers::pi;

struct Flume {
  double d = 0.5, T = 1.0, aI = 0.05, aR = 0.015, dx = 0.005;
  double k = waves::wavenumberFromPeriod(1.0, 0.5);
  double eta(double x, double t) const {
    const double w = 2 * pi / T;
    return aI * std::cos(w * t - k * x) + aR * std::cos(w * t + k * x + 0.9);
  }
  // The water near each gauge (columns within 0.04 m of it), bed at z = 0: columns of
  // spacing dx hanging from the surface (top particle dx/2 below d + eta), so the surface is
  // known without a lattice's staircase.
  ParticleStore at(double t, const std::vector<double>& gauges) const {
    ParticleStore ps;
    ps.dimension = 2;
    ps.dx = dx;
    const double m = 1000 * dx * dx;
    for (const double xg : gauges)
      for (int i = -8; i < 8; ++i) {
        const double x = xg + (i + 0.5) * dx, top = d + eta(x, t);
        for (double z = top - 0.5 * dx; z > 0; z -= dx)
          ps.push_back(x, 0, z, 0, 0, 0, 1000, 0, m, ps.size(), ParticleType::fluid, 0);
      }
    return ps;
  }
};

std::vector<std::vector<double>> rows(const std::filesystem::path& file) {
  std::ifstream is(file);
  std::vector<std::vector<double>> out;
  for (std::string line; std::getline(is, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> r;
    for (double v; ls >> v;) r.push_back(v);
    out.push_back(r);
  }
  return out;
}

}  // namespace

// K_R = 0.3 from gauges 0, 0.1 L, 0.25 L over 6 periods sampled every T/25: both methods
// within 0.01 and the incident height within 2 %.
TEST(Reflection, SyntheticParticleSequence) {
  TempCase tc;
  const Flume f;
  const double L = 2 * pi / f.k;
  const std::vector<double> xg = {2.0, 2.0 + 0.1 * L, 2.0 + 0.25 * L};
  std::ostringstream dict;
  dict << "type reflection; gauges ((" << xg[0] << " 0) (" << xg[1] << " 0) (" << xg[2]
       << " 0)); stillWaterLevel 0.5; period 1; window (1 7); g 9.81;";
  Reflection r("reflection1", Dictionary::parse(dict.str()), context(tc, 2, 1.5 * f.dx));
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.04 * i;
    r.step(f.at(t, xg), t);
  }
  r.finish();
  ASSERT_EQ(r.lastResults().size(), 2u);
  for (const auto& res : r.lastResults()) {
    std::cout << "[ reflect ] Hi " << res.hi << " Hr " << res.hr << " K_R " << res.kr << " (error "
              << res.kr - 0.3 << ")\n";
    EXPECT_NEAR(res.kr, 0.3, 0.01);
    EXPECT_NEAR(res.hi, 2 * f.aI, 0.02 * 2 * f.aI);
  }
  const auto file = tc.dir() / "postProcessing" / "reflection1" / "0" / "reflection.dat";
  ASSERT_EQ(r.file(), file);
  const auto data = rows(file);
  ASSERT_EQ(data.size(), 1u);  // the window's row, none again at finish
  ASSERT_EQ(data[0].size(), 9u);
  EXPECT_NEAR(data[0][0], 7.0, 1e-9);
  EXPECT_NEAR(data[0][1], 1.0, 1e-9);
  EXPECT_NEAR(data[0][2], 7.0, 1e-9);
  EXPECT_NEAR(data[0][5], r.lastResults()[0].kr, 1e-6);
  EXPECT_NEAR(data[0][8], r.lastResults()[1].kr, 1e-6);
  std::ifstream is(file);
  const std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("# Gauge 2 ("), std::string::npos);
  EXPECT_NE(text.find("GodaSuzuki_KR"), std::string::npos);
  EXPECT_NE(text.find("MansardFunke_Hi"), std::string::npos);
  // The gauges' elevation record, every sample.
  const auto eta = rows(tc.dir() / "postProcessing" / "reflection1" / "0" / "surfaceElevation.dat");
  ASSERT_EQ(eta.size(), 201u);
  EXPECT_NEAR(eta[0][1], f.eta(xg[0], 0), f.dx / 4);
}

// Gauges half a wavelength apart at the period: an error at `gauges` naming the spacing.
TEST(Reflection, SingularSpacingIsADictionaryError) {
  TempCase tc;
  const double L = waves::wavelength(1.2, 0.5);
  std::ostringstream dict;
  dict << "type reflection;\ngauges ((3 0) (" << 3 + 0.5 * L << " 0));\ndepth 0.5;\nperiod 1.2;\n";
  try {
    Reflection r("refl", Dictionary::parse(dict.str(), "controlDict"), context(tc, 2, 0.01));
    FAIL() << "expected an error";
  } catch (const FatalIOError& e) {
    EXPECT_EQ(e.key(), "gauges");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("multiple of L/2"), std::string::npos) << e.what();
  }
}

TEST(Reflection, DictionaryErrors) {
  TempCase tc;
  const auto make = [&](const std::string& text) {
    return Reflection("refl", Dictionary::parse("type reflection; gauges ((3 0) (3.3 0)); " + text),
                      context(tc, 2, 0.01));
  };
  EXPECT_THROW(make("period 1.2;"), FatalIOError);                           // no depth
  EXPECT_THROW(make("depth 0.5; period 1.2; band (0.5 1);"), FatalIOError);  // two choices
  EXPECT_THROW(make("depth 0.5; methods (MansardFunke);"), FatalIOError);    // two gauges only
  EXPECT_THROW(make("depth 0.5; methods (Goda);"), FatalIOError);
  EXPECT_THROW(make("depth 0.5; window (5 2);"), FatalIOError);
  EXPECT_THROW(make("depth 0.5; pair (0 2);"), FatalIOError);
  EXPECT_NO_THROW(make("stillWaterLevel 0.6; bedLevel 0.1; band (0.5 1.2);"));
}

// Without a window: a row every analysisInterval of samples and one at finish(); the type is
// registered for controlDict and postProcess.
TEST(Reflection, AnalysisIntervalRowsAndRegistration) {
  EXPECT_TRUE(FunctionObject::Selector::instance().has("reflection"));
  TempCase tc;
  const Flume f;
  const double L = 2 * pi / f.k;
  const std::vector<double> xg = {1.0, 1.0 + 0.2 * L};
  std::ostringstream dict;
  dict << "type reflection; gauges ((" << xg[0] << " 0) (" << xg[1]
       << " 0)); depth 0.5; frequency 1; analysisInterval 2;";
  Reflection r("r", Dictionary::parse(dict.str()), context(tc, 2, 1.5 * f.dx));
  EXPECT_EQ(r.analyses().size(), 1u);  // GodaSuzuki only with two gauges
  for (int i = 0; i <= 125; ++i) r.step(f.at(0.04 * i, xg), 0.04 * i);
  r.finish();
  const auto data = rows(r.file());
  ASSERT_EQ(data.size(), 3u);  // t = 2, 4 and 5 (finish)
  EXPECT_NEAR(data[0][0], 2.0, 1e-9);
  EXPECT_NEAR(data[1][0], 4.0, 1e-9);
  EXPECT_NEAR(data[2][0], 5.0, 1e-9);
  for (const auto& row : data) {
    EXPECT_NEAR(row[1], 0.0, 1e-12);  // from the first sample
    EXPECT_NEAR(row[5], 0.3, 0.01);
  }
}

// The same waves on a fixed lattice (the water is the lattice points below the surface, a
// staircase of dx steps): the surface finder's error (up to ~dx/4) now enters the records.
// At a_I = 20 dx both methods are within 0.01 of K_R = 0.3 (measured: 0.0045 Goda & Suzuki,
// 0.0005 Mansard & Funke; at a_I = 10 dx Goda & Suzuki was 0.013 off).
TEST(Reflection, LatticeStaircase) {
  TempCase tc;
  Flume f;
  f.dx = 0.0025;
  const double L = 2 * pi / f.k;
  const std::vector<double> xg = {2.0, 2.0 + 0.1 * L, 2.0 + 0.25 * L};
  std::ostringstream dict;
  dict << "type reflection; gauges ((" << xg[0] << " 0) (" << xg[1] << " 0) (" << xg[2]
       << " 0)); stillWaterLevel 0.5; period 1; window (1 7);";
  Reflection r("lattice", Dictionary::parse(dict.str()), context(tc, 2, 1.5 * f.dx));
  for (int i = 0; i <= 175; ++i) {
    const double t = 0.04 * i;
    ParticleStore ps;
    for (const double x : xg) {
      const double x0 = f.dx * std::floor((x - 0.02) / f.dx);
      sph::test::addBlock(ps, {x0, 0, 0}, {x0 + 0.04, 0, 0.6}, f.dx, 2,
                          [&](double px, double, double pz) { return pz < f.d + f.eta(px, t); });
    }
    r.step(ps, t);
  }
  r.finish();
  ASSERT_EQ(r.lastResults().size(), 2u);
  for (const auto& res : r.lastResults()) {
    std::cout << "[ lattice ] K_R " << res.kr << " (error " << res.kr - 0.3 << "), Hi " << res.hi << '\n';
    EXPECT_NEAR(res.kr, 0.3, 0.01);
    EXPECT_NEAR(res.hi, 2 * f.aI, 0.02 * 2 * f.aI);
  }
}
