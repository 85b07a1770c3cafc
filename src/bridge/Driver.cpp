#include "kinonav/bridge/Driver.h"

namespace kinonav::bridge {

const char* toString(DriverMode m) {
  switch (m) {
    case DriverMode::kAutonomous: return "autonomous";
    case DriverMode::kManual: return "manual";
    case DriverMode::kStandToggle: return "stand-toggle";
  }
  return "unknown";
}

}  // namespace kinonav::bridge
