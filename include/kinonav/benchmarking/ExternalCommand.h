#pragma once
/// \file
/// Runs an external program (OMPL's ompl_benchmark_statistics, python3 for plots) and captures its
/// output.

#include <string>
#include <vector>

namespace kinonav {

struct ExternalCommandResult {
  int exit_code = -1;  ///< the program's exit status; 128 + signal when killed by a signal
  std::string output;  ///< stdout and stderr, interleaved
};

/// Runs argv[0] (looked up in PATH) with \p argv, without a shell, stdin from /dev/null, and waits
/// for it. Throws std::runtime_error naming the program when it cannot be started (not found, not
/// executable).
ExternalCommandResult runExternalCommand(const std::vector<std::string>& argv);

/// True when \p program is found in PATH (or is an executable path).
bool programAvailable(const std::string& program);

}  // namespace kinonav
