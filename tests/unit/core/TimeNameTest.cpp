#include <gtest/gtest.h>

#include "io/TimeName.hpp"

using sph::timeName;

TEST(TimeName, GeneralFormatAsOpenFOAM) {
  EXPECT_EQ(timeName(0), "0");
  EXPECT_EQ(timeName(-0.0), "0");
  EXPECT_EQ(timeName(0.05), "0.05");
  EXPECT_EQ(timeName(0.1), "0.1");
  EXPECT_EQ(timeName(1.25), "1.25");
  EXPECT_EQ(timeName(20), "20");
  EXPECT_EQ(timeName(1e-5), "1e-05");
  EXPECT_EQ(timeName(0.0001), "0.0001");
  EXPECT_EQ(timeName(123456), "123456");
  EXPECT_EQ(timeName(1234567), "1.23457e+06");
}

TEST(TimeName, RoundOffIsHidden) {
  EXPECT_EQ(timeName(0.1 + 0.2), "0.3");  // 0.30000000000000004
  double t = 0;
  for (int i = 0; i < 10; ++i) t += 0.1;  // 0.9999999999999999
  EXPECT_EQ(timeName(t), "1");
  EXPECT_EQ(timeName(0.1 + 0.2, 17), "0.30000000000000004");
}

TEST(TimeName, Precision) {
  EXPECT_EQ(timeName(1.23456, 3), "1.23");
  EXPECT_EQ(timeName(1.23456, 10), "1.23456");
  EXPECT_EQ(timeName(0.125, 2), "0.12");  // round half to even, as printf
  EXPECT_EQ(timeName(2.5, 0), "2");       // precision below 1 is taken as 1
}
