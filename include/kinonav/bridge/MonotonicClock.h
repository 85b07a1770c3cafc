#pragma once
/// \file
/// CLOCK_MONOTONIC in integer nanoseconds, and sleeping until an absolute deadline on it.
/// Fixed-rate loops add a period to their previous deadline (never "now + period"), so the
/// rate does not drift with the loop's own run time.

#include <cstdint>

namespace kinonav::bridge {

/// Nanoseconds on CLOCK_MONOTONIC (the clock std::chrono::steady_clock uses on Linux).
std::int64_t monotonicNanoseconds();
/// The same in seconds.
double monotonicSeconds();
/// Sleeps until CLOCK_MONOTONIC reaches \p deadline_ns (absolute; signals do not shorten it).
void sleepUntil(std::int64_t deadline_ns);
/// Seconds to nanoseconds, rounded.
std::int64_t toNanoseconds(double seconds);

}  // namespace kinonav::bridge
