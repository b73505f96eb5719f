// A target wave and its ramp from a dictionary: defaults, and errors at the key's line.
#include <gtest/gtest.h>

#include "waves/WaveDictionary.hpp"

using namespace sph;
using namespace sph::waves;

TEST(WaveDictionary, ReadsTheWaveAndDefaults) {
  const Dictionary d = Dictionary::parse("height 0.12; period 1.2; depth 0.5;");
  const StokesParameters p = readStokesParameters(d, 9.8, 1025);
  EXPECT_EQ(p.height, 0.12);
  EXPECT_EQ(p.period, 1.2);
  EXPECT_EQ(p.depth, 0.5);
  EXPECT_EQ(p.order, 2);
  EXPECT_EQ(p.phase, 0.0);
  EXPECT_EQ(p.g, 9.8);
  EXPECT_EQ(p.rho, 1025);
  const Ramp r = readRamp(d, p.period);
  EXPECT_EQ(r.type(), Ramp::Type::halfCosine);
  EXPECT_NEAR(r.time(), 2.4, 1e-15);
  const Ramp none = readRamp(Dictionary::parse("ramp none;"), 1.0);
  EXPECT_EQ(none.value(0.0), 1.0);
}

TEST(WaveDictionary, ErrorsNameTheKey) {
  const auto keyOf = [](const std::string& text) {
    try {
      const Dictionary d = Dictionary::parse(text, "waveProperties");
      readStokesParameters(d);
      readRamp(d, 1.0);
    } catch (const FatalIOError& e) {
      return e.key();
    }
    return std::string("none");
  };
  EXPECT_EQ(keyOf("period 1.2; depth 0.5;"), "height");
  EXPECT_EQ(keyOf("height 0.1; period 1.2; depth 0.5; order 3;"), "order");
  EXPECT_EQ(keyOf("height 0.1; period -1; depth 0.5;"), "period");
  EXPECT_EQ(keyOf("height 0.1; period 1.2; depth 0.5; ramp linear;"), "ramp");
  // H/L = 0.3 / 2.05 = 0.146 > Sorensen's limit 0.111 at d = 0.5, T = 1.2.
  EXPECT_EQ(keyOf("height 0.3; period 1.2; depth 0.5;"), "height");
  EXPECT_EQ(keyOf("height 0.3; period 1.2; depth 0.5; order 1;"), "none");
}
