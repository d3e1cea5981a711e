#include "serve/build_runner.h"

#include <gtest/gtest.h>

#include <chrono>

namespace sp {
namespace {

TEST(ChildBuild, CollectsOutputAndExitCode) {
  BuildRun run = runChildBuild({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"}, nullptr);
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_FALSE(run.cancelled);
  EXPECT_EQ(run.out, "out\n");
  EXPECT_EQ(run.err, "err\n");
}

TEST(ChildBuild, CancelSendsSigintAndWaits) {
  auto start = std::chrono::steady_clock::now();
  int polls = 0;
  BuildRun run = runChildBuild({"/bin/sh", "-c", "trap 'echo stopped; exit 130' INT; sleep 30 & wait"},
                               [&] { return ++polls > 3; });
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(run.cancelled);
  EXPECT_EQ(run.exitCode, 130);
  EXPECT_EQ(run.out, "stopped\n");
  EXPECT_LT(seconds, 10.0);  // a hang guard, not a timing claim
}

TEST(ChildBuild, AMissingProgramIsAFailedRun) {
  BuildRun run = runChildBuild({"/nonexistent/shadowplay", "build"}, nullptr);
  EXPECT_NE(run.exitCode, 0);
}

TEST(BuildErrorText, KeepsTheLocatedMessageWithItsLineAndCaretAndDropsProgress) {
  std::string err =
      "parse: 1/2 (50%)\n"
      "scenes/a.yaml:4:7: error: unknown key 'keyframe'; did you mean 'keyframes'?\n"
      "    keyframe:\n"
      "    ^\n";
  EXPECT_EQ(buildErrorText(err),
            "scenes/a.yaml:4:7: error: unknown key 'keyframe'; did you mean 'keyframes'?\n    keyframe:\n    ^");
  EXPECT_EQ(buildErrorText("render: 3/9 (33%)\nprimary: no path found\n"), "primary: no path found");
}

}  // namespace
}  // namespace sp
