// libFuzzer target: RobotModel::fromYaml. An accepted robot must pass its own validate() again
// and have finite limits and footprint.
#include "FuzzSupport.h"
#include "kinonav/robot/RobotModel.h"

namespace {

void checkRobot(const kinonav::RobotModel& r) {
  using kinonav::fuzz::requireFinite;
  for (const double v : {r.max_vel_x, r.max_vel_x_backwards, r.max_vel_y, r.max_vel_theta, r.max_vel_trans,
                         r.acc_lim_x, r.acc_lim_y, r.acc_lim_theta, r.footprint_radius}) {
    requireFinite(v, "a robot limit");
    if (v < 0.0) kinonav::fuzz::bug("a robot limit is negative");
  }
  for (const auto& p : r.footprint) {
    requireFinite(p.x(), "footprint x");
    requireFinite(p.y(), "footprint y");
  }
  requireFinite(r.maxSpeed(), "maxSpeed()");
  requireFinite(r.inscribedRadius(), "inscribedRadius()");
  r.validate();  // an accepted robot is valid; an InputError here would be a bug
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = kinonav::fuzz::writeScratch("robot.yaml", data, size);
  kinonav::RobotModel robot;
  bool parsed = false;
  kinonav::fuzz::acceptOnlyInputError([&] {
    robot = kinonav::RobotModel::fromYaml(path);
    parsed = true;
  });
  if (parsed) {
    try {
      checkRobot(robot);
    } catch (const std::exception& e) {
      kinonav::fuzz::bug(std::string("accepted robot fails validate(): ") + e.what());
    }
  }
  return 0;
}
