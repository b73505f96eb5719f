// bin/plotPostProcessing: its Python port of the Stokes formulas against formulas.md (a), and a
// surfaceElevation.dat written from StokesWave (C++) plotted with the theory overlaid: the
// script's theory must match the library's (RMS misfit 0.00 % of H) and a PNG must appear.
// Skipped where Debian's /usr/bin/python3 lacks numpy or matplotlib.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../core/TempCase.hpp"
#include "waves/StokesWave.hpp"

using namespace sph;

namespace {

const std::string script = std::string(SPH_SOURCE_DIR) + "/bin/plotPostProcessing";

bool havePython() {
  return std::system("/usr/bin/python3 -c 'import numpy, matplotlib' > /dev/null 2>&1") == 0;
}

std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  status = pclose(p);
  return out;
}

}  // namespace

TEST(WavePlotScript, TheoryPortMatchesFormulas) {
  if (!havePython()) GTEST_SKIP() << "/usr/bin/python3 without numpy/matplotlib";
  int status = -1;
  const std::string out = run(script + " -checkTheory", status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out.find("FAIL"), std::string::npos) << out;
}

TEST(WavePlotScript, SurfaceElevationWithTheoryOverlay) {
  if (!havePython()) GTEST_SKIP() << "/usr/bin/python3 without numpy/matplotlib";
  test::TempCase tc;
  waves::StokesParameters p;
  p.height = 0.12, p.period = 1.2, p.depth = 0.5, p.phase = 0.4;
  const waves::StokesWave wave(p);
  const auto dir = tc.dir() / "postProcessing" / "gauges" / "0";
  std::filesystem::create_directories(dir);
  {
    std::ofstream os(dir / "surfaceElevation.dat");
    os.precision(10);
    const double xs[] = {1.0, 2.5, 6.0};
    for (int g = 0; g < 3; ++g) os << "# Gauge " << g << " (" << xs[g] << " 0)\n";
    os << "#  Time  0  1  2\n";
    for (int i = 0; i <= 1200; ++i) {
      const double t = 0.01 * i;
      os << t;
      for (const double x : xs) os << ' ' << wave.eta(x, t);
      os << '\n';
    }
  }
  int status = -1;
  const std::string out =
      run(script + " -case " + tc.dir().string() + " -theory 0.12 1.2 0.5 -phase 0.4", status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("gauge 2 x = 6: RMS misfit 0.00 % of H"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "surfaceElevation.png")) << out;
  // A wrong phase is seen: the misfit is then far from 0.
  const std::string wrong = run(script + " -case " + tc.dir().string() + " -theory 0.12 1.2 0.5", status);
  EXPECT_EQ(wrong.find("gauge 2 x = 6: RMS misfit 0.00 % of H"), std::string::npos) << wrong;
}
