#include "serve/serve_server.h"

#include <gtest/gtest.h>

namespace sp {
namespace {

TEST(BuildLogSummary, ReadsEachStageLineAndWhatRanInBuildOrder) {
  const std::string log =
      "scene scenes/small.yaml\n"
      "parse\tcached\t0.01 s\n"
      "primary\tran\t0.25 s\tkey frame 2 changed\n"
      "\tscholar phase 1 of 1 planned\n"
      "secondary\tran\t0.5 s\tinput primary/plan.json changed\n"
      "ok\n";
  BuildLogSummary summary = summarizeBuildLog(log);
  ASSERT_EQ(summary.stages.size(), 3u);
  EXPECT_FALSE(summary.stages["parse"]["ran"].get<bool>());
  EXPECT_DOUBLE_EQ(summary.stages["primary"]["seconds"].get<double>(), 0.25);
  EXPECT_EQ(summary.stages["primary"]["reason"], "key frame 2 changed");
  EXPECT_EQ(summary.reran, nlohmann::json({"primary", "secondary"}));
}

TEST(BuildLogSummary, AFailedParseLeavesOnlyItsLine) {
  BuildLogSummary summary = summarizeBuildLog("scene a.yaml\nparse\tran\t0.1 s\tscene changed\nfailed: a.yaml:3:1: ...\n");
  EXPECT_EQ(summary.stages.size(), 1u);
  EXPECT_EQ(summary.reran, nlohmann::json({"parse"}));
  EXPECT_TRUE(summarizeBuildLog("").stages.empty());
}

}  // namespace
}  // namespace sp
