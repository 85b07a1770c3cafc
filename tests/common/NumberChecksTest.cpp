// The shared sign checks: what passes, what throws, and the message that names owner, field and value.

#include "kinonav/common/InputError.h"
#include "kinonav/common/NumberChecks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace kinonav;

namespace {
std::string invalidArgumentMessage(void (*check)(double, const char*, const char*), double value) {
  try {
    check(value, "Owner", "field");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}
}  // namespace

TEST(NumberChecks, PositiveRejectsZeroNegativeAndNonFinite) {
  EXPECT_NO_THROW(requirePositive(1e-300, "Owner", "field"));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {0.0, -1.0, nan, inf, -inf})
    EXPECT_NE(invalidArgumentMessage(&requirePositive, bad), "no exception") << bad;
  EXPECT_EQ(invalidArgumentMessage(&requirePositive, -2.5), "Owner: field must be finite and > 0, got -2.500000");
}

TEST(NumberChecks, NonNegativeAcceptsZero) {
  EXPECT_NO_THROW(requireNonNegative(0.0, "Owner", "field"));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {-1e-300, nan, inf})
    EXPECT_NE(invalidArgumentMessage(&requireNonNegative, bad), "no exception") << bad;
  EXPECT_EQ(invalidArgumentMessage(&requireNonNegative, -1.0), "Owner: field must be finite and >= 0, got -1.000000");
}

TEST(NumberChecks, PositiveFieldIsAnInputErrorNamingSourceAndField) {
  EXPECT_NO_THROW(requirePositiveField(0.5, "robots/x.yaml", "max_speed"));
  try {
    requirePositiveField(0.0, "robots/x.yaml", "max_speed");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "robots/x.yaml");
    EXPECT_EQ(e.field(), "max_speed");
    EXPECT_NE(std::string(e.what()).find("must be a finite number > 0, got 0.000000"), std::string::npos) << e.what();
  }
}
