#include "kinonav/common/NumberText.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

using kinonav::shortestDecimal;

TEST(NumberText, ShortestDecimalReadsBackExactly) {
  EXPECT_EQ(shortestDecimal(0.05), "0.05");
  EXPECT_EQ(shortestDecimal(5.1e307), "5.1e+307");
  EXPECT_EQ(shortestDecimal(1e-9), "1e-09");
  EXPECT_EQ(shortestDecimal(100.0), "100");
  EXPECT_EQ(shortestDecimal(-3.0), "-3");
  EXPECT_EQ(shortestDecimal(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortestDecimal(std::numeric_limits<double>::infinity()), "inf");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  for (int i = 0; i < 2000; ++i) {
    const double v = std::pow(10.0, exponent(rng)) * (i % 2 ? -1.0 : 1.0);
    EXPECT_EQ(std::strtod(shortestDecimal(v).c_str(), nullptr), v) << shortestDecimal(v);
  }
}
