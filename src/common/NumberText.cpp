#include "kinonav/common/NumberText.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace kinonav {

std::string shortestDecimal(double v) {
  char buf[40];
  if (std::isfinite(v) && std::fabs(v) < 1e15 && v == std::trunc(v)) {  // whole numbers without an exponent: 100, not 1e+02
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::isnan(v) || std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace kinonav
