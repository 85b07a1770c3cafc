#pragma once
/// \file
/// SIGINT / SIGTERM -> a process-wide stop flag, for programs that drive a robot.

#include <atomic>

namespace kinonav::bridge {

/// The handler only stores into lock-free atomics (async-signal-safe). It is installed with
/// SA_RESETHAND: the first signal asks for a clean stop (zero velocity, manual mode), a second
/// one terminates the process at once (the robot's own command timeout then stops it).
class SignalStop {
public:
  /// Installs the handler for SIGINT and SIGTERM (again, if called again). Throws
  /// std::runtime_error when sigaction fails.
  static void install();
  /// Restores the default dispositions.
  static void uninstall();
  static bool requested() { return flag().load(std::memory_order_relaxed); }
  /// The flag itself, for CommandStreamerParams::stop_flag.
  static const std::atomic<bool>& flag();
  /// Number of the signal that set the flag, 0 if none.
  static int signalNumber();
  /// Clears the flag (tests, or a program that handles a stop and carries on).
  static void reset();
};

}  // namespace kinonav::bridge
