// libFuzzer target: the navigation layer's Scenario::fromYaml (parsing and validation only; the
// map and robot files it names are not loaded). Seeds name "scenario.yaml" itself as map and
// robot, so the file-exists checks pass and the fuzzer reaches the rest of the schema.
#include "FuzzSupport.h"
#include "kinonav/navigation/Scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = kinonav::fuzz::writeScratch("scenario.yaml", data, size);
  kinonav::fuzz::acceptOnlyInputError([&] {
    const kinonav::Scenario s = kinonav::Scenario::fromYaml(path);
    using kinonav::fuzz::requireFinite;
    if (s.goals.empty()) kinonav::fuzz::bug("scenario without goals accepted");
    for (const auto& g : s.goals) {
      requireFinite(g.x, "goal x");
      requireFinite(g.y, "goal y");
      requireFinite(g.yaw, "goal yaw");
      requireFinite(g.dwell, "goal dwell");
    }
    for (const double v : {s.start.x, s.start.y, s.start.yaw, s.start.vx, s.start.vy, s.start.wz}) requireFinite(v, "start");
    requireFinite(s.time_limit, "time_limit");
    if (!(s.time_limit > 0.0)) kinonav::fuzz::bug("time_limit not positive");
    requireFinite(s.planner.time_limit, "planner.time_limit");
    requireFinite(s.lidar.range_max, "lidar.range_max");
    requireFinite(s.lidar.fov, "lidar.fov");
  });
  return 0;
}
