#pragma once
/// \file
/// CPU time of the calling thread: what a computation costs on a machine shared with other work,
/// where wall time also counts the other processes.

#include <time.h>

namespace kinonav {

/// This thread's CPU time [s] since an arbitrary origin (CLOCK_THREAD_CPUTIME_ID).
inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace kinonav
