// The stage file formats read back what they wrote, and refuse what is not theirs.
#include <gtest/gtest.h>

#include "formats/frames_file.h"
#include "formats/motion_file.h"
#include "formats/phase_file.h"
#include "formats/trajectory_file.h"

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

TEST(TrajectoryFile, FacingRoundTripsAndDefaultsToRight) {
  Trajectory t;
  t.actor = "scholar";
  t.fps = 25;
  for (int facing : {1, -1}) {
    TrajectoryFrame f;
    f.t = facing < 0 ? 0.04 : 0.0;
    f.facing = facing;
    t.frames.push_back(f);
  }
  const std::string text = trajectoryToJson(t);
  auto back = trajectoryFromJson(text);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->frames[0].facing, 1);
  EXPECT_EQ(back->frames[1].facing, -1);
  std::string bad = text;
  const size_t at = bad.rfind("\"facing\":-1");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 12, "\"facing\":0 ");
  EXPECT_FALSE(trajectoryFromJson(bad).isOk());
}

// One joint with a triangle part, for motion.json's outlines.
Actor oneTriangleActor() {
  Actor a;
  a.name = "tri";
  a.layer = "stage";
  for (int id = 1; id <= kJointCount; ++id) {
    Joint j;
    j.id = id;
    j.name = "j" + std::to_string(id);
    j.parent = id == 1 ? 0 : 1;
    if (id == 1) j.part.outline = {{0.1, 0.0}, {0.3, 0.0}, {0.3, 0.2}};
    a.puppet.joints.push_back(j);
  }
  return a;
}

TEST(MotionFile, FacingIsWrittenPerFrameWithTheMirroredOutlines) {
  Scene scene;
  const Actor actor = oneTriangleActor();
  Configuration q{};
  q[0] = 1.0, q[1] = 0.5;
  const std::vector<TimedConfiguration> frames{{0.0, q}, {0.04, q}};
  const std::string text = motionFileJson(scene, actor, 25, frames, nlohmann::json::object(),
                                          nlohmann::json::object(), {1, -1});
  const nlohmann::json file = nlohmann::json::parse(text);
  EXPECT_EQ(file["frames"][0]["facing"], 1);
  EXPECT_EQ(file["frames"][1]["facing"], -1);
  // Facing right the triangle lies right of the pelvis (x 1.1 .. 1.3); facing left, mirrored
  // about x = 1 and in reverse order: (0.7, 0.7), (0.7, 0.5), (0.9, 0.5).
  EXPECT_NEAR(file["frames"][0]["parts"]["j1"][1][0].get<double>(), 1.3, 1e-12);
  const nlohmann::json mirrored = file["frames"][1]["parts"]["j1"];
  ASSERT_EQ(mirrored.size(), 3u);
  EXPECT_NEAR(mirrored[0][0].get<double>(), 0.7, 1e-12);
  EXPECT_NEAR(mirrored[0][1].get<double>(), 0.7, 1e-12);
  EXPECT_NEAR(mirrored[2][0].get<double>(), 0.9, 1e-12);
  auto back = motionFileFromJson(text);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->facings, (std::vector<int>{1, -1}));
  EXPECT_EQ(back->frames[1].q, q);  // the puppet's own angles, whatever the facing
}

}  // namespace
}  // namespace sp
