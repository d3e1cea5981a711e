// The primary stage end to end: determinism, per-phase caching, and its errors.
#include <gtest/gtest.h>

#include "formats/phase_file.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/parse/parse_stage.h"
#include "stages/primary/primary_stage.h"
#include "test_scenes.h"

namespace sp {
namespace {

using sp::testing::makeTempDir;
using sp::testing::readAll;
using sp::testing::writeScene;

// Builds parse + primary; returns the status and fills the outcomes.
Status buildPrimary(const std::string& scene, const std::string& outDir, std::vector<StageOutcome>& outcomes,
                    const std::string& planner = "biased") {
  RealFileSystem fs;
  SilentProgress progress;
  StageEngine engine(fs, progress);
  EXPECT_TRUE(engine.add(makeParseStage()).isOk());
  EXPECT_TRUE(engine.add(makePrimaryStage()).isOk());
  BuildOptions options;
  options.planner = planner;
  outcomes.clear();
  return engine.build(scene, outDir, options, "", outcomes);
}

const char* kThreeFrames =
    "      - {t: 0, x: 0.4, y: 0.6}\n"
    "      - {t: 4, x: 1.6, y: 0.6}\n"
    "      - {t: 8, x: 2.8, y: 0.6}\n";

std::vector<std::string> notesOf(const std::vector<StageOutcome>& outcomes) {
  for (auto& o : outcomes)
    if (o.stage == "primary") return o.notes;
  return {};
}

TEST(PrimaryStage, SameInputsGiveByteIdenticalPlansForBothPlanners) {
  std::string dir = makeTempDir();
  std::string scene = writeScene(dir, "walk", kThreeFrames);
  for (std::string planner : {"biased", "plain"}) {
    std::vector<StageOutcome> outcomes;
    ASSERT_TRUE(buildPrimary(scene, dir + "/a-" + planner, outcomes, planner).isOk());
    ASSERT_TRUE(buildPrimary(scene, dir + "/b-" + planner, outcomes, planner).isOk());
    for (const char* file : {"primary/phase-00.json", "primary/phase-01.json", "primary/plan.json"}) {
      std::string a = readAll(dir + "/a-" + planner + "/" + file);
      ASSERT_FALSE(a.empty()) << file;
      EXPECT_EQ(a, readAll(dir + "/b-" + planner + "/" + file)) << planner << " " << file;
    }
    auto waypoints = readPhaseWaypoints(readAll(dir + "/a-" + planner + "/primary/phase-01.json"));
    ASSERT_TRUE(waypoints.isOk());
    EXPECT_NEAR(waypoints->front().q[0], 1.6, 1e-12);
    EXPECT_NEAR(waypoints->back().q[0], 2.8, 1e-12);
    EXPECT_EQ(waypoints->front().swingForward.size(), 2u);
  }
}

TEST(PrimaryStage, ChangingTheLastKeyFrameReplansOnlyTheLastPhase) {
  std::string dir = makeTempDir();
  std::string scene = writeScene(dir, "walk", kThreeFrames);
  std::vector<StageOutcome> outcomes;
  ASSERT_TRUE(buildPrimary(scene, dir + "/out", outcomes).isOk());
  std::string first = readAll(dir + "/out/primary/phase-00.json");
  writeScene(dir, "walk",
             "      - {t: 0, x: 0.4, y: 0.6}\n      - {t: 4, x: 1.6, y: 0.6}\n      - {t: 9, x: 2.6, y: 0.7}\n");
  ASSERT_TRUE(buildPrimary(scene, dir + "/out", outcomes).isOk());
  auto notes = notesOf(outcomes);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0], "scholar phase 1 of 2 reused");
  EXPECT_NE(notes[1].find("scholar phase 2 of 2 planned"), std::string::npos) << notes[1];
  EXPECT_EQ(readAll(dir + "/out/primary/phase-00.json"), first);
  auto last = readPhaseWaypoints(readAll(dir + "/out/primary/phase-01.json"));
  ASSERT_TRUE(last.isOk());
  EXPECT_NEAR(last->back().q[0], 2.6, 1e-12);
}

TEST(PrimaryStage, KeyFrameInCollisionNamesFrameTimeObjectAndPlace) {
  std::string dir = makeTempDir();
  std::string scene = writeScene(dir, "sunk", "      - {t: 0, x: 0.4, y: 0.6}\n      - {t: 3.5, x: 2.0, y: 0.3}\n");
  std::vector<StageOutcome> outcomes;
  Status s = buildPrimary(scene, dir + "/out", outcomes);
  ASSERT_EQ(s.code(), StatusCode::kBadInput);
  EXPECT_NE(s.message().find(scene + ":"), std::string::npos) << s.message();  // file:line:col of the key frame
  EXPECT_NE(s.message().find("key frame 2 of actor 'scholar' (t = 3.5 s"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("touches 'ground'"), std::string::npos) << s.message();
}

TEST(PrimaryStage, UnsolvablePhaseFailsWithTreeSizesAndHintAndEarlierPhaseStaysCached) {
  std::string dir = makeTempDir();
  // The last key frame stands inside a closed box: no path reaches it.
  const std::string frames =
      "      - {t: 0, x: 0.4, y: 0.6}\n      - {t: 4, x: 1.8, y: 0.6}\n      - {t: 8, x: 2.65, y: 0.7}\n";
  std::string scene = writeScene(dir, "boxed", frames, "{seed: 5, step: 0.05, iterations: 3000, restarts: 3}", true);
  std::vector<StageOutcome> outcomes;
  Status s = buildPrimary(scene, dir + "/out", outcomes);
  ASSERT_EQ(s.code(), StatusCode::kFailed) << s.message();
  EXPECT_NE(s.message().find("phase 2 of actor 'scholar'"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("not solved within 3000 iterations over 3 attempts"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("start tree"), std::string::npos);
  EXPECT_NE(s.message().find("goal tree"), std::string::npos);
  EXPECT_NE(s.message().find("raise planner.iterations"), std::string::npos);
  EXPECT_NE(s.message().find("add a key frame"), std::string::npos);
  // Phase 1 was planned and recorded; the next build reuses it and fails on phase 2 again.
  std::string first = readAll(dir + "/out/primary/phase-00.json");
  ASSERT_FALSE(first.empty());
  s = buildPrimary(scene, dir + "/out", outcomes);
  EXPECT_EQ(s.code(), StatusCode::kFailed);
  auto notes = notesOf(outcomes);
  ASSERT_FALSE(notes.empty());
  EXPECT_EQ(notes[0], "scholar phase 1 of 2 reused");
}

}  // namespace
}  // namespace sp
