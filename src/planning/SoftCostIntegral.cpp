#include "kinonav/planning/SoftCostIntegral.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

int softCostSampleCount(const Costmap& costmap, double maxSpeed, double duration) {
  // eq. 17: I_c = v_max tau / R samples (rounded up; both ends included).
  return std::max(2, static_cast<int>(std::ceil(maxSpeed * duration / costmap.resolution())) + 1);
}

}  // namespace kinonav
