// The streamer's send loop must not allocate: every operator new in this test executable is
// counted while a streamer runs against a driver that allocates nothing itself.

#include "kinonav/bridge/CommandStreamer.h"
#include "kinonav/bridge/MonotonicClock.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <new>
#include <thread>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// GCC pairs the malloc inside operator new with the free inside operator delete only after
// inlining and then warns about a "mismatch" that is the intended implementation.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's temporary buffer uses it): left to the runtime, under
// ASan it allocates as "operator new" and the free() below is an alloc-dealloc mismatch.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace kinonav;
using namespace kinonav::bridge;

namespace {

// Counts calls and feeds odometry back on every poll, so the callback path runs as well.
class CountingDriver : public Driver {
public:
  const char* name() const override { return "counting"; }
  bool sendVelocity(double vx, double, double) override {
    velocity.fetch_add(1);
    last_vx.store(vx);
    return true;
  }
  bool sendHeartbeat() override {
    heartbeats.fetch_add(1);
    return true;
  }
  bool setMode(DriverMode) override { return true; }
  bool emergencyStop() override { return true; }
  int poll() override {
    Odometry o;
    o.x = static_cast<double>(velocity.load());
    deliverOdometry(o);
    return 1;
  }
  DriverStats stats() const override { return {}; }
  std::atomic<long> velocity{0}, heartbeats{0};
  std::atomic<double> last_vx{0.0};
};

}  // namespace

TEST(CommandStreamerAllocation, SendLoopAndSetpointsAllocateNothing) {
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/deeprobotics_lite3.yaml"));
  CountingDriver driver;
  CommandStreamerParams p;
  p.rate_hz = 200.0;  // many cycles in a short window
  p.heartbeat_hz = 20.0;
  CommandStreamer streamer(driver, robot, p);
  streamer.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // thread start-up may allocate
  const long cycles_before = driver.velocity.load();
  g_counting = true;
  const double end = monotonicSeconds() + 0.5;
  double v = 0.0;
  while (monotonicSeconds() < end) {
    v = v > 0.5 ? 0.0 : v + 0.01;
    streamer.setSetpoint({v, 0.0, 0.0});
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  g_counting = false;
  const long cycles = driver.velocity.load() - cycles_before;
  streamer.stop();
  EXPECT_GE(cycles, 50);
  EXPECT_GT(driver.heartbeats.load(), 5);
  EXPECT_GT(streamer.odometryCount(), 50u);
  EXPECT_EQ(g_allocations.load(), 0) << "allocations during " << cycles << " send cycles";
  // The counter works: an allocation while counting is seen.
  g_counting = true;
  auto* probe = new int(3);
  g_counting = false;
  delete probe;
  EXPECT_EQ(g_allocations.load(), 1);
}
