#pragma once
// Running the built programs from tests: one place for "run it, capture stdout / stderr / exit
// code" (runProgram) and for a program that runs in the background while the test talks to it
// (ChildProcess). No shell is involved: arguments are passed as they are.

#include <sys/types.h>

#include <string>
#include <vector>

namespace kinonav::test {

/// What a finished program did.
struct ProgramResult {
  int exitCode = -1;      ///< exit status; -1 when it did not exit (signal, time limit, not started)
  int signal = 0;         ///< the signal that ended it, 0 if none
  bool timedOut = false;  ///< killed (SIGKILL) after the time limit
  std::string out;        ///< stdout
  std::string err;        ///< stderr
  double seconds = 0.0;   ///< wall time
  /// stdout then stderr, for messages that may go to either.
  std::string output() const { return out + err; }
};

/// Runs argv[0] (a path) with \p argv, waits at most \p timeoutSeconds (then kills it) and captures
/// stdout and stderr. They go to \p stdoutPath / \p stderrPath when given (the files stay), else to
/// temporary files under the build tree that are removed afterwards.
ProgramResult runProgram(const std::vector<std::string>& argv, double timeoutSeconds = 600.0,
                         const std::string& stdoutPath = "", const std::string& stderrPath = "");

/// \p line split at white space (no quoting: the tests' paths contain no blanks).
std::vector<std::string> splitArguments(const std::string& line);

/// The whole content of a file ("" when it cannot be read).
std::string readFile(const std::string& path);

/// Seconds on the steady clock.
double steadyNow();

/// A program running in the background with stdout and stderr together in one file; killed when
/// the object dies if still running.
class ChildProcess {
public:
  ChildProcess(const std::vector<std::string>& argv, std::string outputPath);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  void signal(int sig);
  /// Exit code, 128 + signal when killed, -1 when still running after \p timeoutSeconds (then killed).
  int wait(double timeoutSeconds);
  /// Waits until the output contains \p text; false after \p timeoutSeconds.
  bool waitForOutput(const std::string& text, double timeoutSeconds) const;
  std::string output() const { return readFile(out_); }

private:
  pid_t pid_ = -1;
  bool exited_ = false;
  std::string out_;
};

}  // namespace kinonav::test

#ifdef KINONAV_CLI
namespace kinonav::test {
/// `kinonav ARGS` (ARGS split at white space).
inline ProgramResult runKinonav(const std::string& args, double timeoutSeconds = 600.0) {
  std::vector<std::string> argv{KINONAV_CLI};
  for (std::string& a : splitArguments(args)) argv.push_back(std::move(a));
  return runProgram(argv, timeoutSeconds);
}
/// `kinonav` with \p args as they are.
inline ProgramResult runKinonav(const std::vector<std::string>& args, double timeoutSeconds = 600.0) {
  std::vector<std::string> argv{KINONAV_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  return runProgram(argv, timeoutSeconds);
}
}  // namespace kinonav::test
#endif
