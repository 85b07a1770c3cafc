#pragma once
/// \file
/// Numbers written for people and files: the shortest decimal that reads back as the same double.

#include <string>

namespace kinonav {

/// Shortest "%g" text that strtod reads back as exactly \p v ("0.05", "5.1e+307", "nan", "inf"); whole
/// numbers below 1e15 in plain digits ("100", "-3").
std::string shortestDecimal(double v);

}  // namespace kinonav
