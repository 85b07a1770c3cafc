#include "kinonav/bridge/DeepRoboticsSimPeer.h"
#include "kinonav/bridge/DeepRoboticsProtocol.h"

#include "LoopbackPeer.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

using namespace kinonav;
using namespace kinonav::bridge;
using namespace kinonav::bridge::deeprobotics;

namespace {

RobotModel lite3() { return RobotModel::fromYaml(test::sourcePath("robots/deeprobotics_lite3.yaml")); }

void sleepSeconds(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

struct Peer {
  explicit Peer(SimPeerParams p = {}) {
    p.listen = Ipv4Endpoint::loopback(0);
    p.state_to = state.localEndpoint();
    peer = std::make_unique<DeepRoboticsSimPeer>(lite3(), p);
    thread = std::thread([this] { peer->run(stop); });
  }
  ~Peer() { shutdown(); }
  void shutdown() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  void simple(std::int32_t code) {
    std::uint8_t b[kSimpleCommandSize];
    encodeSimpleCommand(code, 0, b);
    ASSERT_TRUE(commander.sendTo(peer->localEndpoint(), b, sizeof b));
  }
  void velocity(double vx, double vy, double wz) {
    std::uint8_t b[kPayloadCommandSize];
    const std::int32_t codes[3] = {kVelocityX, kVelocityY, kYawRate};
    const double v[3] = {vx, vy, wz};
    for (int i = 0; i < 3; ++i) {
      encodePayloadCommand(codes[i], v[i], b);
      ASSERT_TRUE(commander.sendTo(peer->localEndpoint(), b, sizeof b));
    }
  }
  // Waits until the peer logged \p n commands (the bound only keeps a broken peer from hanging
  // the test; a loaded machine may delay the peer's thread by far more than its usual 1 ms).
  void settle(std::size_t n) {
    test::waitFor([&] { return peer->events().size() + peer->stats().rejected >= n; }, 30.0);
  }
  UdpSocket commander{Ipv4Endpoint::loopback(0)};
  UdpSocket state{Ipv4Endpoint::loopback(0)};
  std::atomic<bool> stop{false};
  std::unique_ptr<DeepRoboticsSimPeer> peer;
  std::thread thread;
};

}  // namespace

TEST(DeepRoboticsSimPeer, VelocityActsOnlyInAutonomousModeWhileStanding) {
  Peer p;
  double vx, vy, wz;
  p.velocity(0.3, 0.1, 0.2);
  p.settle(3);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  EXPECT_EQ(p.peer->stats().ignored_velocity, 3u);
  p.simple(kAutonomousMode);
  p.velocity(0.3, 0.1, 0.2);
  p.settle(7);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.3);
  EXPECT_EQ(vy, 0.1);
  EXPECT_EQ(wz, 0.2);
  p.simple(kStandToggle);  // lie down: stops and ignores velocity
  p.velocity(0.3, 0.1, 0.2);
  p.settle(11);
  EXPECT_FALSE(p.peer->standing());
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  p.simple(kStandToggle);
  p.velocity(0.2, 0.0, 0.0);
  p.settle(15);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.2);
  p.simple(kSoftEmergencyStop);
  p.velocity(0.2, 0.0, 0.0);
  p.settle(19);
  EXPECT_FALSE(p.peer->autonomous());
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  p.simple(kAutonomousMode);
  p.velocity(2.0, 0.0, 0.0);  // beyond the limit: the body clamps it
  p.settle(23);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 1.0);
  p.simple(kManualMode);
  p.settle(24);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  EXPECT_EQ(p.peer->stats().commands, 24u);
}

namespace {

/// The body-frame vx command the peer's body tracks, as a step function of the peer's clock,
/// rebuilt from what the peer logged: the mode / stand commands and velocity commands at their
/// receive times, and its own timeouts. (The peer applies a command at the time it logs it.)
struct CommandStep {
  double t = 0.0;
  double vx = 0.0;
};

std::vector<CommandStep> vxCommandHistory(const std::vector<SimPeerEvent>& events,
                                          const std::vector<SimPeerTimeout>& timeouts, const RobotModel& robot) {
  std::vector<CommandStep> steps;
  bool autonomous = false, standing = true;  // SimPeerParams defaults: manual mode, standing
  for (const SimPeerEvent& e : events) {
    switch (e.code) {
      case kAutonomousMode: autonomous = true; break;
      case kManualMode:
      case kSoftEmergencyStop:
        autonomous = false;
        steps.push_back({e.t, 0.0});
        break;
      case kStandToggle:
        standing = !standing;
        steps.push_back({e.t, 0.0});
        break;
      case kVelocityX:
        if (autonomous && standing) steps.push_back({e.t, std::clamp(e.value, -robot.max_vel_x_backwards, robot.max_vel_x)});
        break;
      default: break;
    }
  }
  for (const SimPeerTimeout& t : timeouts) steps.push_back({t.stopped_at, 0.0});
  std::stable_sort(steps.begin(), steps.end(), [](const CommandStep& a, const CommandStep& b) { return a.t < b.t; });
  return steps;
}

/// Closed form of one axis of the peer's body, dv/dt = clamp((c - v) / T, -a, a) (a first-order
/// lag T behind an acceleration limit a): advances position x and velocity v by dt under a
/// constant command c. At the limit while |c - v| > a T (a ramp), then exponential.
void advanceLagAxis(double c, double T, double a, double dt, double& x, double& v) {
  double err = c - v;
  if (std::fabs(err) > a * T) {
    const double s = err > 0.0 ? 1.0 : -1.0;
    const double ramp = std::min(dt, (std::fabs(err) - a * T) / a);
    x += v * ramp + 0.5 * s * a * ramp * ramp;
    v += s * a * ramp;
    dt -= ramp;
    err = c - v;
  }
  if (dt > 0.0) {
    const double decay = -std::expm1(-dt / T);  // 1 - e^{-dt/T}
    x += c * dt - err * T * decay;
    v += err * decay;
  }
}

/// (x, vx) the peer's body must report at peer time \p t for the command history \p steps, from
/// rest at x = 0 (the body is at rest until the first command).
std::pair<double, double> expectedXAndVx(const std::vector<CommandStep>& steps, double T, double a, double t) {
  double x = 0.0, v = 0.0, c = 0.0, now = steps.empty() ? t : std::min(t, steps.front().t);
  for (const CommandStep& s : steps) {
    if (s.t >= t) break;
    advanceLagAxis(c, T, a, s.t - now, x, v);
    now = s.t;
    c = s.vx;
  }
  advanceLagAxis(c, T, a, t - now, x, v);
  return {x, v};
}

/// Reads every state packet waiting on \p socket into \p out; false on a malformed packet.
bool drainStates(UdpSocket& socket, std::vector<Odometry>& out) {
  std::uint8_t b[512];
  long n;
  while ((n = socket.receive(b, sizeof b)) >= 0) {
    const StateParse s = parseState(b, static_cast<std::size_t>(n));
    if (s.error != PacketError::kNone) {
      ADD_FAILURE() << "state packet: " << describe(s.error);
      return false;
    }
    out.push_back(s.odometry);
  }
  return true;
}

double medianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

// Everything below is asserted on the peer's own clock (its log, its timeout records and the
// stamps of the state packets it sent), not on the wall clock of the test: on a loaded machine
// or under ASan the peer's thread may run late, and that must not fail these tests. The waits
// (test::waitFor, the streaming loops) only bound how long a broken peer can hang a test.

TEST(DeepRoboticsSimPeer, StopsWithinItsTimeoutWhenTheSenderDies) {
  Peer p;
  p.simple(kAutonomousMode);
  // A sender streaming at 50 Hz that is then killed (sends nothing more, not even zeros).
  for (int k = 0; k < 25; ++k) {
    p.velocity(0.5, 0.0, 0.3);
    sleepSeconds(0.02);
  }
  std::vector<Odometry> states;
  // Until the peer has all 76 commands, stopped after the last one and sent state after the stop.
  auto stoppedAfterLast = [&] {
    if (!drainStates(p.state, states)) return true;
    const auto timeouts = p.peer->timeouts();
    const auto events = p.peer->events();
    return events.size() == 76u && !timeouts.empty() && std::fabs(timeouts.back().last_command - events.back().t) < 1e-6 &&
           !states.empty() && states.back().stamp > timeouts.back().stopped_at;
  };
  ASSERT_TRUE(test::waitFor(stoppedAfterLast, 30.0));
  const auto timeouts = p.peer->timeouts();
  const auto events = p.peer->events();
  const SimPeerTimeout stop = timeouts.back();
  const double timeout = SimPeerParams{}.command_timeout;
  // An earlier timeout is right only where the sender (the test thread) was starved for longer
  // than the timeout: the peer received nothing for that long after that command.
  for (std::size_t k = 0; k + 1 < timeouts.size(); ++k) {
    const auto next = std::find_if(events.begin(), events.end(),
                                   [&](const SimPeerEvent& e) { return e.t > timeouts[k].last_command + 1e-6; });
    ASSERT_NE(next, events.end());
    EXPECT_GT(next->t - timeouts[k].last_command, timeout) << "timeout " << k << " while commands kept coming";
  }
  for (const SimPeerTimeout& t : timeouts) EXPECT_GE(t.stopped_at - t.last_command, timeout);  // never early
  // Never late while running: the peer checks the timeout before every state packet, so no state
  // packet may be stamped after the deadline and before the stop. A peer that checked it less
  // often (or later) would send some at 50 Hz. How late the stop came is then the time the peer
  // was not running at all, which the same packets show as a gap.
  double gap = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const double s = states[i].stamp;
    if (s > stop.last_command + timeout + 1e-6) {
      EXPECT_GE(s, stop.stopped_at - 1e-9) << "state sent after the deadline, before the stop";
    }
    if (i > 0 && s >= stop.stopped_at && states[i - 1].stamp <= stop.stopped_at) gap = s - states[i - 1].stamp;
  }
  const double delay = stop.stopped_at - stop.last_command;
  std::printf("[ timeout  ] robot stopped %.1f ms after the last velocity command (timeout %.0f ms); state gap "
              "around the stop %.1f ms; %zu timeouts\n",
              delay * 1e3, timeout * 1e3, gap * 1e3, timeouts.size());
  double vx, vy, wz;
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  EXPECT_EQ(wz, 0.0);
  // The body then decays with its lag / deceleration limit.
  ASSERT_TRUE(test::waitFor([&] { return std::fabs(p.peer->odometry().vx_body) < 1e-3; }, 30.0));
  EXPECT_EQ(p.peer->stats().timeouts, timeouts.size());
}

TEST(DeepRoboticsSimPeer, SendsStateAtFiftyHertzThatIntegratesTheCommands) {
  const RobotModel robot = lite3();
  const SimPeerParams params;
  const double created = monotonicSeconds();  // the peer's schedule starts after this
  Peer p;
  p.simple(kAutonomousMode);
  std::vector<Odometry> states;
  // Streams 0.4 m/s at about 50 Hz until the peer has sent a state stamped 1.2 s (its clock)
  // after the first velocity command it received, however late it ran.
  const double motion = 1.2;
  double first_velocity = -1.0;
  const double give_up = monotonicSeconds() + 60.0;
  while (monotonicSeconds() < give_up) {
    p.velocity(0.4, 0.0, 0.0);
    const double until = monotonicSeconds() + 0.02;
    while (monotonicSeconds() < until) {
      p.state.waitReadable(2000000);
      ASSERT_TRUE(drainStates(p.state, states));
    }
    if (first_velocity < 0.0)
      for (const SimPeerEvent& e : p.peer->events())
        if (e.code == kVelocityX) {
          first_velocity = e.t;
          break;
        }
    if (first_velocity >= 0.0 && !states.empty() && states.back().stamp >= first_velocity + motion) break;
  }
  ASSERT_GE(first_velocity, 0.0) << "the peer received no velocity command";
  ASSERT_GE(states.back().stamp, first_velocity + motion) << "gave up after 60 s";
  p.shutdown();  // the log and timeouts are complete now

  // Rate, on the peer's stamps. The peer sends on an absolute 20 ms schedule that starts when
  // run() starts (after `created`), at most one packet per slot, each at or after its slot; a
  // slot it wakes too late for is skipped. (1) Never faster: the j-th packet is stamped at least
  // j periods after the start, whatever the load. (2) The rate itself: an interval is the period
  // plus the difference of two wake-up delays, which is symmetric about zero, so the median
  // interval stays at 20 ms while more than half the slots are kept; +-2 ms (45.5 to 55.6 Hz)
  // leaves room for wake-up jitter of a few ms on a loaded machine and fails a peer off by 10 %.
  const double period = 1.0 / params.state_rate_hz;
  std::vector<double> intervals;
  double earliest_start = 1e300, longest = 0.0;
  for (std::size_t j = 0; j < states.size(); ++j) {
    earliest_start = std::min(earliest_start, states[j].stamp - static_cast<double>(j) * period);
    if (j > 0) {
      intervals.push_back(states[j].stamp - states[j - 1].stamp);
      EXPECT_GT(intervals.back(), 0.0) << "stamps must increase (packet " << j << ")";
      longest = std::max(longest, intervals.back());
    }
  }
  const double median = medianOf(intervals);
  const test::RateStats r = test::rateOf([&] {
    std::vector<double> s;
    for (const Odometry& o : states) s.push_back(o.stamp);
    return s;
  }(), params.state_rate_hz);
  std::printf("[ state    ] %zu state packets: median interval %.3f ms, mean %.2f Hz, jitter sd %.3f ms, longest gap "
              "%.1f ms\n",
              states.size(), median * 1e3, r.mean_rate, r.jitter_sd * 1e3, longest * 1e3);
  EXPECT_GE(earliest_start, created - 1e-6) << "more packets than 50 Hz slots since the peer started";
  EXPECT_NEAR(median, period, 0.002);

  // Integration: every packet's x and vx against the closed-form body model driven by the
  // commands at the times the peer received them (its log, and any timeout of its own). The peer
  // integrates in sub-steps of <= 1 ms that are exact on each piece except the one containing the
  // switch from the acceleration ramp to the exponential (error ~ a h^2 / T ~ 1e-5); 1 mm is what
  // 0.4 m/s covers in 2.5 ms, so a command applied late, a wrong lag or limit would fail.
  const auto steps = vxCommandHistory(p.peer->events(), p.peer->timeouts(), robot);
  const double T = params.sim.time_constant, a = robot.acc_lim_x;
  double worst_x = 0.0, worst_v = 0.0;
  for (const Odometry& o : states) {
    const auto [x, v] = expectedXAndVx(steps, T, a, o.stamp);
    EXPECT_NEAR(o.x, x, 1e-3) << "at t = first velocity command + " << o.stamp - first_velocity << " s";
    EXPECT_NEAR(o.vx_body, v, 1e-3) << "at t = first velocity command + " << o.stamp - first_velocity << " s";
    EXPECT_EQ(o.vx_world, o.vx_body);  // yaw stays 0
    EXPECT_EQ(o.y, 0.0);
    worst_x = std::max(worst_x, std::fabs(o.x - x));
    worst_v = std::max(worst_v, std::fabs(o.vx_body - v));
  }
  std::printf("[ state    ] against the closed-form body model: worst |x error| %.2e m, |vx error| %.2e m/s\n", worst_x,
              worst_v);
  // 1.2 s behind the 0.15 s lag (0.4 / 0.15 > a = 1 m/s^2, so a 0.25 s ramp first): at cruise.
  const Odometry& last = states.back();
  EXPECT_NEAR(last.vx_body, 0.4, 0.01);
  EXPECT_GT(last.x, 0.4 * (motion - 0.15 - 0.15));
  EXPECT_LT(last.x, 0.4 * (last.stamp - first_velocity));
}

TEST(DeepRoboticsSimPeer, LogsEveryCommandAndCountsGarbage) {
  test::TempDir dir("simpeer");
  Peer p;
  p.simple(kHeartbeat);
  p.simple(kAutonomousMode);
  p.velocity(0.1, -0.2, 0.3);
  const std::uint8_t junk[7] = {1, 2, 3, 4, 5, 6, 7};
  ASSERT_TRUE(p.commander.sendTo(p.peer->localEndpoint(), junk, sizeof junk));
  std::uint8_t nan_cmd[kPayloadCommandSize];
  encodePayloadCommand(kVelocityX, std::nan(""), nan_cmd);
  ASSERT_TRUE(p.commander.sendTo(p.peer->localEndpoint(), nan_cmd, sizeof nan_cmd));
  p.settle(7);
  p.shutdown();
  EXPECT_EQ(p.peer->stats().rejected, 2u);
  const std::string path = dir.file("log.csv");
  p.peer->writeLog(path);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,code,value");
  std::vector<std::pair<int, double>> rows;
  double prev_t = 0.0;
  while (std::getline(in, line)) {
    double t, v;
    int code;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%d,%lf", &t, &code, &v), 3) << line;
    EXPECT_GE(t, prev_t);
    prev_t = t;
    rows.emplace_back(code, v);
  }
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].first, kHeartbeat);
  EXPECT_EQ(rows[1].first, kAutonomousMode);
  EXPECT_EQ(rows[2], std::make_pair(320, 0.1));
  EXPECT_EQ(rows[3], std::make_pair(325, -0.2));
  EXPECT_EQ(rows[4], std::make_pair(321, 0.3));
}

TEST(DeepRoboticsSimPeer, RejectsBadParameters) {
  SimPeerParams p;
  p.listen = Ipv4Endpoint::loopback(0);
  p.command_timeout = 0.0;
  EXPECT_THROW(DeepRoboticsSimPeer(lite3(), p), std::invalid_argument);
  p.command_timeout = 0.25;
  p.state_rate_hz = -1.0;
  EXPECT_THROW(DeepRoboticsSimPeer(lite3(), p), std::invalid_argument);
}
