#include "kinonav/benchmarking/ExternalCommand.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace kinonav {

namespace {

std::string joinArgs(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + (a.size() > 60 ? a.substr(0, 57) + "..." : a);
  return s;
}

bool isExecutableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

bool programAvailable(const std::string& program) {
  if (program.empty()) return false;
  if (program.find('/') != std::string::npos) return isExecutableFile(program);
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && isExecutableFile(dir + "/" + program)) return true;
  return false;
}

ExternalCommandResult runExternalCommand(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::invalid_argument("runExternalCommand: no program");
  if (!programAvailable(argv.front()))
    throw std::runtime_error("cannot run '" + argv.front() + "': program not found in PATH");

  char outputTemplate[] = "/tmp/kinonav-command-XXXXXX";
  const int outputFd = ::mkstemp(outputTemplate);
  if (outputFd < 0) throw std::runtime_error(std::string("cannot create a temporary file: ") + std::strerror(errno));
  const std::string outputPath = outputTemplate;

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, outputFd, 1);
  posix_spawn_file_actions_adddup2(&actions, outputFd, 2);
  posix_spawn_file_actions_addclose(&actions, outputFd);

  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, argv.front().c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(outputFd);
  if (rc != 0) {
    ::unlink(outputPath.c_str());
    throw std::runtime_error("cannot run '" + joinArgs(argv) + "': " + std::strerror(rc));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      ::unlink(outputPath.c_str());
      throw std::runtime_error("waiting for '" + argv.front() + "' failed: " + std::strerror(errno));
    }
  }
  ExternalCommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  std::ifstream in(outputPath, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  result.output = text.str();
  ::unlink(outputPath.c_str());
  return result;
}

}  // namespace kinonav
