#include "kinonav/navigation/SimulatedRobotBackend.h"

#include <algorithm>
#include <thread>

namespace kinonav {

SimulatedRobotBackend::SimulatedRobotBackend(RobotModel robot, SimulatedQuadrupedParams params, PlanarPose start,
                                             const BodyVelocity& startVelocity, bool realtime)
    : sim_(std::move(robot), params, start), realtime_(realtime), wallStart_(std::chrono::steady_clock::now()) {
  sim_.reset(start, startVelocity.vx, startVelocity.vy, startVelocity.wz);
  sim_.setCommand(startVelocity.vx, startVelocity.vy, startVelocity.wz);  // steady state until told otherwise
}

void SimulatedRobotBackend::advanceTo(double t) {
  if (t > sim_.time()) sim_.step(t - sim_.time());
  if (!realtime_) return;
  const auto due = wallStart_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(t));
  const auto now = std::chrono::steady_clock::now();
  if (now < due) std::this_thread::sleep_until(due);
  else maxLateness_ = std::max(maxLateness_, std::chrono::duration<double>(now - due).count());
}

}  // namespace kinonav
