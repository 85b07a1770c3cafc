// kinonav bench as a program: usage errors exit 2 naming the option or file. (The full run is the
// CTest test bench_smoke, tests/benchmarking/check_smoke_benchmark.py.)

#include "ProgramRun.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace kinonav {
namespace {

test::ProgramResult runBench(const std::string& args) { return test::runKinonav("bench " + args); }

TEST(BenchCommand, HelpAndUsageErrors) {
  const test::ProgramResult help = runBench("--help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--shard"), std::string::npos);
  const std::string smoke = test::sourcePath("benchmarks/smoke.yaml");
  test::TempDir dir("benchcli");
  const test::ProgramResult shard = runBench(smoke + " --out " + dir.path() + " --shard 2/2");
  EXPECT_EQ(shard.exitCode, 2);
  EXPECT_NE(shard.err.find("'2/2'"), std::string::npos) << shard.err;
  const test::ProgramResult both = runBench(smoke + " --out " + dir.path() + " --shard 0/2 --merge");
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_NE(both.err.find("--merge"), std::string::npos) << both.err;
  const test::ProgramResult runs = runBench(smoke + " --out " + dir.path() + " --runs 0");
  EXPECT_EQ(runs.exitCode, 2);
  EXPECT_NE(runs.err.find("--runs"), std::string::npos) << runs.err;
  const test::ProgramResult missing = runBench(dir.file("nope.yaml"));
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
  const test::ProgramResult nothing = runBench(smoke + " --out " + dir.file("empty") + " --merge");
  EXPECT_EQ(nothing.exitCode, 2);
  EXPECT_NE(nothing.err.find("no benchmark logs"), std::string::npos) << nothing.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("empty/smoke.db")));
}

}  // namespace
}  // namespace kinonav
