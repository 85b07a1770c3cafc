// kinonav bench as a program: usage errors exit 2 naming the option or file. (The full run is the
// CTest test bench_smoke, tests/benchmarking/check_smoke_benchmark.py.)

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace kinonav {
namespace {

struct CliRun {
  int exitCode = -1;
  std::string out, err;
};

CliRun runBench(const std::string& args) {
  static int counter = 0;
  const std::string errFile = std::string(KINONAV_BINARY_DIR) + "/test-tmp/bench-stderr-" +
                              std::to_string(::getpid()) + "-" + std::to_string(counter++);
  std::filesystem::create_directories(std::filesystem::path(errFile).parent_path());
  CliRun r;
  const std::string cmd = std::string(KINONAV_CLI) + " bench " + args + " 2>" + errFile;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(errFile);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  std::filesystem::remove(errFile);
  return r;
}

TEST(BenchCommand, HelpAndUsageErrors) {
  const CliRun help = runBench("--help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--shard"), std::string::npos);
  const std::string smoke = test::sourcePath("benchmarks/smoke.yaml");
  test::TempDir dir("benchcli");
  const CliRun shard = runBench(smoke + " --out " + dir.path() + " --shard 2/2");
  EXPECT_EQ(shard.exitCode, 2);
  EXPECT_NE(shard.err.find("'2/2'"), std::string::npos) << shard.err;
  const CliRun both = runBench(smoke + " --out " + dir.path() + " --shard 0/2 --merge");
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_NE(both.err.find("--merge"), std::string::npos) << both.err;
  const CliRun runs = runBench(smoke + " --out " + dir.path() + " --runs 0");
  EXPECT_EQ(runs.exitCode, 2);
  EXPECT_NE(runs.err.find("--runs"), std::string::npos) << runs.err;
  const CliRun missing = runBench(dir.file("nope.yaml"));
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
  const CliRun nothing = runBench(smoke + " --out " + dir.file("empty") + " --merge");
  EXPECT_EQ(nothing.exitCode, 2);
  EXPECT_NE(nothing.err.find("no benchmark logs"), std::string::npos) << nothing.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("empty/smoke.db")));
}

}  // namespace
}  // namespace kinonav
