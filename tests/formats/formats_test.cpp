// The stage file formats read back what they wrote, and refuse what is not theirs.
#include <gtest/gtest.h>

#include "formats/frames_file.h"
#include "formats/phase_file.h"

namespace sp {
namespace {

TEST(PhaseFile, PathsNameTheActorAfterTheFirst) {
  EXPECT_EQ(phaseFilePath(0, "scholar", 3), "primary/phase-03.json");
  EXPECT_EQ(phaseFilePath(1, "lady", 0), "primary/lady-phase-00.json");
}

TEST(PhaseFile, PlanIndexRoundTrips) {
  PlanIndex index;
  index.planner = "biased";
  index.actors.push_back({"scholar", {{"primary/phase-00.json", 0, 2.5}, {"primary/phase-01.json", 2.5, 4}}});
  index.actors.push_back({"lady", {{"primary/lady-phase-00.json", 1, 3}}});
  const std::string text = planIndexJson(index);
  auto back = planIndexFromJson(text);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(planIndexJson(*back), text);
  ASSERT_EQ(back->actors.size(), 2u);
  EXPECT_EQ(back->actors[0].phases[1].file, "primary/phase-01.json");
  EXPECT_DOUBLE_EQ(back->actors[1].phases[0].t1, 3);
  EXPECT_FALSE(planIndexFromJson("not json").isOk());
}

TEST(PhaseFile, SummaryAndWaypointsReadBackWhatWasWritten) {
  PhaseInfo info{"scholar", 1, 1, 2, 2.0, 4.0, "plain", {"near_arm", "far_arm"}};
  PhasePlan plan;
  plan.outcome = PhaseOutcome::kSolved;
  Waypoint a, b;
  a.q[0] = 0.5;
  b.q[0] = 1.5;
  b.q[1] = 0.25;
  a.swingForward = {true, false};
  b.swingForward = {false, true};
  plan.waypoints = {a, b};
  AttemptRecord attempt;
  attempt.iterations = 42;
  attempt.collisionChecks = 99;
  attempt.solved = true;
  plan.attempts = {attempt};
  const std::string text = phaseFileJson(info, plan);

  auto summary = readPhaseSummary(text);
  ASSERT_TRUE(summary.isOk());
  EXPECT_EQ(summary->actor, "scholar");
  EXPECT_EQ(summary->phase, 1);
  EXPECT_EQ(summary->planner, "plain");
  EXPECT_DOUBLE_EQ(summary->stats.at("iterations"), 42);
  EXPECT_DOUBLE_EQ(summary->stats.at("collision_checks"), 99);
  EXPECT_NEAR(summary->stats.at("pelvis_path_length_m"), std::hypot(1.0, 0.25), 1e-12);

  auto waypoints = readPhaseWaypoints(text);
  ASSERT_TRUE(waypoints.isOk());
  ASSERT_EQ(waypoints->size(), 2u);
  EXPECT_EQ((*waypoints)[1].q, b.q);
  EXPECT_EQ((*waypoints)[1].swingForward, b.swingForward);
  EXPECT_FALSE(readPhaseWaypoints("{}").isOk());
}

TEST(FramesFile, IndexRoundTripsAndRefusesOtherFiles) {
  EXPECT_EQ(framePath(0), "frames/00001.png");
  EXPECT_EQ(framePath(250), "frames/00251.png");
  FramesIndex index{25, 1280, 720, {framePath(0), framePath(1)}};
  auto back = framesIndexFromJson(framesIndexJson(index));
  ASSERT_TRUE(back.isOk());
  EXPECT_EQ(back->files, index.files);
  EXPECT_EQ(back->width, 1280);
  EXPECT_DOUBLE_EQ(back->fps, 25);
  EXPECT_FALSE(framesIndexFromJson(R"({"files": [1, 2]})").isOk());
  EXPECT_FALSE(framesIndexFromJson(R"([])").isOk());
}

}  // namespace
}  // namespace sp
