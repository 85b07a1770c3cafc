#include "kinonav/benchmarking/ExternalCommand.h"

#include <gtest/gtest.h>

namespace kinonav {
namespace {

TEST(ExternalCommand, CapturesOutputAndExitCode) {
  const ExternalCommandResult ok = runExternalCommand({"sh", "-c", "echo out; echo err >&2; exit 0"});
  EXPECT_EQ(ok.exit_code, 0);
  EXPECT_NE(ok.output.find("out"), std::string::npos);
  EXPECT_NE(ok.output.find("err"), std::string::npos);
  EXPECT_EQ(runExternalCommand({"sh", "-c", "exit 3"}).exit_code, 3);
  EXPECT_EQ(runExternalCommand({"sh", "-c", "kill -9 $$"}).exit_code, 128 + 9);
  // Arguments pass through without a shell.
  EXPECT_EQ(runExternalCommand({"printf", "%s|", "a b", "$HOME"}).output, "a b|$HOME|");
  // stdin is empty.
  EXPECT_EQ(runExternalCommand({"sh", "-c", "cat; echo done"}).output, "done\n");
}

TEST(ExternalCommand, MissingProgramIsAnError) {
  EXPECT_FALSE(programAvailable("kinonav-no-such-program"));
  EXPECT_TRUE(programAvailable("sh"));
  EXPECT_THROW(runExternalCommand({"kinonav-no-such-program"}), std::runtime_error);
  EXPECT_THROW(runExternalCommand({}), std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
