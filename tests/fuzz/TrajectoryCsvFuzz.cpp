// libFuzzer target: Trajectory::readCsv. An accepted trajectory is non-empty, all finite, with
// strictly increasing times.
#include "FuzzSupport.h"
#include "kinonav/trajectory/Trajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = kinonav::fuzz::writeScratch("trajectory.csv", data, size);
  kinonav::fuzz::acceptOnlyInputError([&] {
    const kinonav::Trajectory traj = kinonav::Trajectory::readCsv(path);
    if (traj.empty()) kinonav::fuzz::bug("empty trajectory accepted");
    for (std::size_t i = 0; i < traj.size(); ++i) {
      const auto& s = traj.samples()[i];
      for (const double v : {s.t, s.x, s.y, s.yaw, s.vx, s.vy, s.wz, s.ax, s.ay}) kinonav::fuzz::requireFinite(v, "a sample value");
      if (i > 0 && !(s.t > traj.samples()[i - 1].t)) kinonav::fuzz::bug("times do not strictly increase");
    }
  });
  return 0;
}
