// kinonav-faultylink: a loopback UDP relay between the driver bridge and a motion host
// (kinonav-simrobot or a robot) that injects network faults (bridge/FaultyLink): seeded loss,
// delay with jitter, reordering, duplication and outages, the same both ways.

#include "../kinonav/CommandLine.h"

#include "kinonav/bridge/FaultyLink.h"
#include "kinonav/bridge/SignalStop.h"
#include "kinonav/common/InputError.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <sstream>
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

double probability(const CommandLine& cl, const std::string& name) {
  const double p = cl.number(name, 0.0);
  if (p < 0.0 || p > 1.0) cl.fail("option '--" + name + "': must be a probability in [0, 1], got '" + cl.value(name) + "'");
  return p;
}

/// "A:B" as two numbers (seconds or milliseconds), A <= B when \p ordered.
void pairOption(const CommandLine& cl, const std::string& name, bool ordered, double& a, double& b) {
  const std::string text = cl.value(name);
  std::istringstream in(text);
  char colon = 0;
  if (!(in >> a >> colon >> b) || colon != ':' || !(in >> std::ws).eof() || a < 0.0 || b < 0.0 || !std::isfinite(a) ||
      !std::isfinite(b) || (ordered && b < a))
    cl.fail("option '--" + name + "': expected " + (ordered ? "MIN:MAX with 0 <= MIN <= MAX" : "START:LENGTH, both >= 0") +
            ", got '" + text + "'");
}

int run(const std::vector<std::string>& args) {
  CommandLine cl(
      "faultylink",
      "kinonav-faultylink [--listen HOST:PORT] [--robot HOST:PORT] [--state-listen HOST:PORT] [--loss P] "
      "[--delay-ms MIN:MAX] [--reorder P] [--duplicate P] [--outage START:LENGTH] [--seed N] [--duration S]",
      "UDP relay with network faults between the driver bridge and a DeepRobotics motion host. Point the\n"
      "bridge at --listen (kinonav simulate --bridge HOST:PORT), and the robot's state at --state-listen\n"
      "(kinonav-simrobot --state-to HOST:PORT); commands go on to --robot, state back to the bridge (the\n"
      "sender of the commands). Every fault applies to both directions, drawn from --seed.\n"
      "Runs until SIGINT / SIGTERM or --duration, then prints what it did to each direction.",
      {{"listen", "HOST:PORT", "where the bridge sends its commands (default 127.0.0.1:43895)"},
       {"robot", "HOST:PORT", "the motion host's command port (default 127.0.0.1:43893)"},
       {"state-listen", "HOST:PORT", "where the motion host sends its state (default 127.0.0.1:43898)"},
       {"loss", "P", "probability a datagram is lost (default 0)"},
       {"delay-ms", "MIN:MAX", "delay of each datagram, uniform in [MIN, MAX] ms (default 0:0)"},
       {"reorder", "P", "probability a datagram is held back by --reorder-ms more (default 0)"},
       {"reorder-ms", "MS", "extra delay of a held-back datagram (default 50)"},
       {"duplicate", "P", "probability a datagram is delivered twice (default 0)"},
       {"outage", "START:LENGTH", "both directions cut from START for LENGTH seconds after the start"},
       {"seed", "N", "seed of the fault draws (default 1)"},
       {"duration", "S", "exit after S seconds (default: run until a signal)"}});
  cl.setProgramName("kinonav-faultylink");
  if (!cl.parse(args)) return kExitOk;

  bridge::FaultyLinkParams p;
  p.bridge_side = endpointOption(cl, "listen", "127.0.0.1:43895", true);
  p.robot = endpointOption(cl, "robot", "127.0.0.1:43893", false);
  p.robot_side = endpointOption(cl, "state-listen", "127.0.0.1:43898", true);
  bridge::LinkFaults f;
  f.loss = probability(cl, "loss");
  f.reorder = probability(cl, "reorder");
  f.duplicate = probability(cl, "duplicate");
  f.reorder_delay = cl.number("reorder-ms", 50.0) * 1e-3;
  if (f.reorder_delay < 0.0) cl.fail("option '--reorder-ms': must be >= 0, got '" + cl.value("reorder-ms") + "'");
  if (cl.has("delay-ms")) {
    pairOption(cl, "delay-ms", true, f.delay_min, f.delay_max);
    f.delay_min *= 1e-3;
    f.delay_max *= 1e-3;
  }
  p.to_robot = p.to_bridge = f;
  if (cl.has("outage")) {
    bridge::LinkOutage o;
    pairOption(cl, "outage", false, o.start, o.duration);
    p.outages.push_back(o);
  }
  const int seed = cl.integer("seed", 1);
  if (seed < 0) cl.fail("option '--seed': must be >= 0, got '" + cl.value("seed") + "'");
  p.seed = static_cast<std::uint64_t>(seed);
  const double duration = cl.has("duration") ? cl.positiveNumber("duration", 1.0) : 0.0;

  bridge::SignalStop::install();
  std::unique_ptr<bridge::FaultyLink> link;
  try {
    link = std::make_unique<bridge::FaultyLink>(p);
  } catch (const std::invalid_argument& e) {
    cl.fail(e.what());
  } catch (const std::runtime_error& e) {
    cl.fail(e.what());
  }
  std::cout << "kinonav-faultylink: bridge side " << link->bridgeSide().toString() << ", robot side "
            << link->robotSide().toString() << ", commands to " << p.robot.toString() << std::endl;
  link->run(bridge::SignalStop::flag(), duration);
  std::cout << link->summary() << std::flush;
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return kinonav::cli::runWithExitCodes("kinonav-faultylink",
                                        [&] { return run(std::vector<std::string>(argv + 1, argv + argc)); });
}
