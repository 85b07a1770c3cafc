// kinonav-simrobot: a simulated DeepRobotics motion host for the driver bridge. It speaks the
// robot's UDP protocol (docs/driver-protocol.md), moves a SimulatedQuadruped with the velocity
// commands it receives in autonomous mode, stops on its own 250 ms command timeout, sends
// state packets at 50 Hz and logs every command it received.

#include "../kinonav/CommandLine.h"

#include "kinonav/bridge/DeepRoboticsSimPeer.h"
#include "kinonav/common/FileSystem.h"
#include "kinonav/bridge/Ipv4Endpoint.h"
#include "kinonav/bridge/SignalStop.h"
#include "kinonav/common/InputError.h"
#include "kinonav/robot/RobotModel.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace kinonav;
using namespace kinonav::cli;

bridge::Ipv4Endpoint endpointOption(const CommandLine& cl, const std::string& name, const std::string& fallback,
                                    bool allowPortZero) {
  const std::string text = cl.valueOr(name, fallback);
  bridge::Ipv4Endpoint e;
  std::string why;
  if (!bridge::Ipv4Endpoint::tryParse(text, e, &why)) cl.fail("option '--" + name + "': " + why);
  if (!allowPortZero && e.port == 0) cl.fail("option '--" + name + "': port 0 is not a destination, got '" + text + "'");
  return e;
}

int run(const std::vector<std::string>& args) {
  CommandLine cl(
      "simrobot",
      "kinonav-simrobot [--listen HOST:PORT] [--state-to HOST:PORT] [--robot YAML] [--log FILE.csv] "
      "[--timeout-ms MS] [--duration S]",
      "Simulated DeepRobotics (Jueying / Lite3) motion host. Receives UDP commands on --listen, applies\n"
      "velocity commands (320 vx, 325 vy, 321 yaw rate) only in autonomous mode (0x21010C03), stops when\n"
      "no velocity command arrived for --timeout-ms, sends state packets (code 2305) to --state-to at\n"
      "50 Hz and, with --log, writes every command received as CSV t,code,value (t: CLOCK_MONOTONIC s).\n"
      "Runs until SIGINT / SIGTERM or --duration.",
      {{"listen", "HOST:PORT", "command address to bind (default 127.0.0.1:43893)"},
       {"state-to", "HOST:PORT", "where state packets go (default 127.0.0.1:43897)"},
       {"robot", "YAML", "robot file: limits of the simulated body, driver.sign = its native axis signs\n"
                         "                              (default robots/deeprobotics_lite3.yaml)"},
       {"log", "FILE.csv", "write the received commands here on exit"},
       {"timeout-ms", "MS", "robot-side command timeout (default 250)"},
       {"duration", "S", "exit after S seconds (default: run until a signal)"},
       {"state-rate", "HZ", "state packets per second (default 50)"},
       {"time-constant", "S", "first-order velocity lag of the body (default 0.15)"},
       {"noise", "SIGMA", "velocity disturbance [m/s per sqrt(s)], yaw rate gets the same in rad/s (default 0)"},
       {"seed", "N", "seed of the disturbance (default 1)"}});
  cl.setProgramName("kinonav-simrobot");
  if (!cl.parse(args)) return kExitOk;

  bridge::SimPeerParams p;
  p.listen = endpointOption(cl, "listen", "127.0.0.1:43893", true);
  p.state_to = endpointOption(cl, "state-to", "127.0.0.1:43897", false);
  p.command_timeout = cl.positiveNumber("timeout-ms", 250.0) * 1e-3;
  p.state_rate_hz = cl.positiveNumber("state-rate", 50.0);
  if (p.state_rate_hz > 1000.0) cl.fail("option '--state-rate': must be <= 1000, got '" + cl.value("state-rate") + "'");
  p.sim.time_constant = cl.number("time-constant", 0.15);
  if (p.sim.time_constant < 0.0)
    cl.fail("option '--time-constant': must be >= 0, got '" + cl.value("time-constant") + "'");
  p.sim.linear_noise = p.sim.angular_noise = cl.number("noise", 0.0);
  if (p.sim.linear_noise < 0.0) cl.fail("option '--noise': must be >= 0, got '" + cl.value("noise") + "'");
  const int seed = cl.integer("seed", 1);
  if (seed < 0) cl.fail("option '--seed': must be >= 0, got '" + cl.value("seed") + "'");
  p.sim.seed = static_cast<std::uint64_t>(seed);
  const double duration = cl.has("duration") ? cl.positiveNumber("duration", 1.0) : 0.0;
  const std::string log = cl.valueOr("log", "");
  if (!log.empty()) {
    const std::filesystem::path parent = std::filesystem::absolute(log).parent_path();
    if (!kinonav::isDirectory(parent))
      cl.fail("option '--log': directory '" + parent.string() + "' does not exist");
  }
  const std::string robotPath = cl.has("robot") ? cl.value("robot") : dataPath("robots/deeprobotics_lite3.yaml");
  const RobotModel robot = RobotModel::fromYaml(robotPath);
  p.native_signs = robot.driver_signs;  // emulate a robot whose axes are what the file says

  bridge::SignalStop::install();
  std::unique_ptr<bridge::DeepRoboticsSimPeer> peer;
  try {
    peer = std::make_unique<bridge::DeepRoboticsSimPeer>(robot, p);
  } catch (const std::runtime_error& e) {
    cl.fail(std::string("option '--listen': ") + e.what());
  }
  // Tests (and people) wait for this line before they start a bridge.
  std::cout << "kinonav-simrobot: " << robot.name << " listening on " << peer->localEndpoint().toString()
            << ", state to " << p.state_to.toString() << ", command timeout " << p.command_timeout * 1e3 << " ms"
            << std::endl;
  peer->run(bridge::SignalStop::flag(), duration);

  if (!log.empty()) peer->writeLog(log);
  for (const auto& t : peer->timeouts()) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "kinonav-simrobot: command timeout: stopped %.1f ms after the last velocity command (t = %.6f)",
                  (t.stopped_at - t.last_command) * 1e3, t.stopped_at);
    std::cout << line << "\n";
  }
  const bridge::SimPeerStats s = peer->stats();
  const Odometry o = peer->odometry();
  char line[320];
  std::snprintf(line, sizeof line,
                "kinonav-simrobot: %s; %llu commands (%llu heartbeats, %llu velocity ignored outside autonomous "
                "mode), %llu rejected, %llu command timeouts, %llu state packets; final pose (%.3f, %.3f, %.3f)",
                bridge::SignalStop::requested() ? "stopped by signal" : "duration reached",
                static_cast<unsigned long long>(s.commands), static_cast<unsigned long long>(s.heartbeats),
                static_cast<unsigned long long>(s.ignored_velocity), static_cast<unsigned long long>(s.rejected),
                static_cast<unsigned long long>(s.timeouts), static_cast<unsigned long long>(s.state_sent), o.x, o.y,
                o.yaw);
  std::cout << line << (log.empty() ? "" : "; log " + log) << std::endl;
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kinonav::cli::runWithExitCodes("kinonav-simrobot",
                                        [&] { return run(std::vector<std::string>(argv + 1, argv + argc)); });
}
