#include "kinonav/bridge/MonotonicClock.h"

#include <cerrno>
#include <cmath>
#include <ctime>

namespace kinonav::bridge {

std::int64_t monotonicNanoseconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

double monotonicSeconds() { return static_cast<double>(monotonicNanoseconds()) * 1e-9; }

void sleepUntil(std::int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1000000000LL);
  // TIMER_ABSTIME: an interrupted sleep is simply resumed towards the same deadline.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

std::int64_t toNanoseconds(double seconds) { return std::llround(seconds * 1e9); }

}  // namespace kinonav::bridge
