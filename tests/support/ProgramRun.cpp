#include "ProgramRun.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace kinonav::test {

namespace {

std::vector<char*> argvPointers(const std::vector<std::string>& argv) {
  std::vector<char*> out;
  for (const auto& a : argv) out.push_back(const_cast<char*>(a.c_str()));
  out.push_back(nullptr);
  return out;
}

/// Waits for \p pid until \p deadline; kills it then. Returns the wait status and whether it was killed.
int waitUntil(pid_t pid, double deadline, bool& killed) {
  killed = false;
  int status = 0;
  for (;;) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    if (steadyNow() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      killed = true;
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::vector<std::string> splitArguments(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

ProgramResult runProgram(const std::vector<std::string>& argv, double timeoutSeconds, const std::string& stdoutPath,
                         const std::string& stderrPath) {
  ProgramResult r;
  if (argv.empty()) return r;
  static std::atomic<int> counter{0};
  const std::string tmp = std::string(KINONAV_BINARY_DIR) + "/test-tmp/run-" + std::to_string(::getpid()) + "-" +
                          std::to_string(counter++);
  const std::string outPath = stdoutPath.empty() ? tmp + ".out" : stdoutPath;
  const std::string errPath = stderrPath.empty() ? tmp + ".err" : stderrPath;
  std::filesystem::create_directories(std::filesystem::path(tmp).parent_path());

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args = argvPointers(argv);
  const double t0 = steadyNow();
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (spawned != 0) {
    r.err = "cannot start " + argv[0];
    return r;
  }
  bool killed = false;
  const int status = waitUntil(pid, t0 + timeoutSeconds, killed);
  r.seconds = steadyNow() - t0;
  r.timedOut = killed;
  if (WIFEXITED(status) && !killed) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = readFile(outPath);
  r.err = readFile(errPath);
  std::error_code ec;
  if (stdoutPath.empty()) std::filesystem::remove(outPath, ec);
  if (stderrPath.empty()) std::filesystem::remove(errPath, ec);
  return r;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, std::string outputPath) : out_(std::move(outputPath)) {
  if (argv.empty()) return;
  std::vector<char*> args = argvPointers(argv);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  if (posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ) != 0) pid_ = -1;
  posix_spawn_file_actions_destroy(&fa);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !exited_) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void ChildProcess::signal(int sig) {
  if (pid_ > 0 && !exited_) ::kill(pid_, sig);
}

int ChildProcess::wait(double timeoutSeconds) {
  if (pid_ <= 0) return -1;
  if (exited_) return -1;
  bool killed = false;
  const int status = waitUntil(pid_, steadyNow() + timeoutSeconds, killed);
  exited_ = true;
  if (killed) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool ChildProcess::waitForOutput(const std::string& text, double timeoutSeconds) const {
  const double end = steadyNow() + timeoutSeconds;
  while (steadyNow() < end) {
    if (readFile(out_).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace kinonav::test
