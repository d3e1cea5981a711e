// A cast (issue 15): every actor through secondary and legs, `avoid` as prioritised planning in
// time (the avoiding actor retimed along its path, stages/legs/retiming.h), caching per actor and
// the same bytes at any -j. Overlaps are checked with plain geometry on motion.json's outlines.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "legs_test_support.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/legs/cast_order.h"
#include "stages/legs/legs_stage.h"
#include "stages/legs/retiming.h"
#include "stages/parse/parse_stage.h"
#include "stages/primary/primary_stage.h"
#include "stages/secondary/secondary_stage.h"

namespace sp {
namespace {

using json = nlohmann::json;
using legs_testing::polygonOf;
using legs_testing::polygonsOverlap;
using testing::makeTempDir;
using testing::readAll;

// --- retiming --------------------------------------------------------------------------------

TEST(Retiming, AClearPathKeepsItsTiming) {
  RetimingRequest r;
  r.frames = 30;
  r.clear = [](long, double) { return true; };
  const Retiming out = retimeAlongPath(r);
  EXPECT_EQ(out.outcome, RetimingOutcome::kUnchanged);
  for (long i = 0; i < 30; ++i) EXPECT_EQ(out.position[static_cast<size_t>(i)], i);
}

// Something crosses the path at positions 18..22 during frames 10..20: the actor waits before it
// (or hurries past first), never stands on it while it is there, and is back on time at the end.
TEST(Retiming, WaitsForACrossingAndCatchesUpByTheAnchor) {
  RetimingRequest r;
  r.frames = 60;
  r.anchors = {59};
  r.clear = [](long frame, double position) { return !(frame >= 10 && frame <= 20 && position >= 18 && position <= 22); };
  const Retiming out = retimeAlongPath(r);
  ASSERT_EQ(out.outcome, RetimingOutcome::kRetimed);
  EXPECT_GT(out.framesChanged, 0);
  EXPECT_EQ(out.position.front(), 0);
  EXPECT_EQ(out.position.back(), 59);
  for (long i = 0; i < 60; ++i) {
    const double p = out.position[static_cast<size_t>(i)];
    EXPECT_TRUE(r.clear(i, p)) << "frame " << i << " at " << p;
    if (i > 0) {
      const double step = p - out.position[static_cast<size_t>(i - 1)];
      EXPECT_GE(step, 0) << "never backwards (frame " << i << ")";
      EXPECT_LE(step, r.maxSpeed + 1e-9) << "at most twice its pace (frame " << i << ")";
      if (i > 1) {  // the speed changes gradually: one substep per frame at most
        const double before = out.position[static_cast<size_t>(i - 1)] - out.position[static_cast<size_t>(i - 2)];
        EXPECT_LE(std::abs(step - before), 1.0 / r.substeps + 1e-9) << "frame " << i;
      }
    }
  }
  // It did not pass before the crossing came (position 18 is reached by frame 10 on its own
  // timing, so it must have waited): at frame 20 it is still short of the crossing.
  EXPECT_LT(out.position[20], 18);
}

TEST(Retiming, AnAnchorKeepsItsOwnFrame) {
  RetimingRequest r;
  r.frames = 40;
  r.anchors = {20, 39};
  r.clear = [](long frame, double position) { return !(frame >= 8 && frame <= 14 && position >= 10 && position <= 14); };
  const Retiming out = retimeAlongPath(r);
  ASSERT_EQ(out.outcome, RetimingOutcome::kRetimed);
  EXPECT_EQ(out.position[20], 20);
  EXPECT_EQ(out.position[39], 39);
}

TEST(Retiming, ABlockThatOutlastsTheTimeToTheAnchorIsReported) {
  RetimingRequest r;
  r.frames = 30;
  r.anchors = {29};
  r.clear = [](long frame, double position) { return !(frame <= 27 && position >= 10 && position <= 12); };
  const Retiming out = retimeAlongPath(r);
  EXPECT_EQ(out.outcome, RetimingOutcome::kBlocked);
  EXPECT_GE(out.blockedFrame, 9);
  EXPECT_LE(out.blockedFrame, 29);
}

// --- cast order -----------------------------------------------------------------------------

TEST(CastLevels, AnActorComesAfterTheActorsItAvoids) {
  Scene scene;
  for (const char* name : {"a", "b", "c", "d"}) scene.actors.push_back(Actor{}), scene.actors.back().name = name;
  scene.actors[0].avoid = {"c"};       // a after c
  scene.actors[1].avoid = {};          // b first
  scene.actors[3].avoid = {"a", "b"};  // d after a
  const auto levels = castLevels(scene);
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[0], (std::vector<size_t>{1, 2}));
  EXPECT_EQ(levels[1], (std::vector<size_t>{0}));
  EXPECT_EQ(levels[2], (std::vector<size_t>{3}));
}

// --- the stage, end to end -------------------------------------------------------------------

// Three actors on flat ground: the general walks on his own at the far right; the lady stands
// in the scholar's way until t = 1.5 s and then walks off to the right; the scholar's key frames
// would walk him into her back. `scholarExtra` goes under the scholar (e.g. his avoid).
std::string writeCastScene(const std::string& dir, const std::string& scholarExtra, double generalEnd = 3.0,
                           double ladyStart = 1.1) {
  const std::string puppets = legs_testing::sourceDir() + "/puppets/";
  std::ofstream f(dir + "/cast.yaml");
  f << "screen: {size: [3.2, 1.8], resolution: [320, 180], fps: 10}\n"
       "lantern: {position: [1.6, 1.2], distance: 1.0, size: 0.1}\n"
       "layers:\n  - {name: stage, depth: 0.0}\n"
       "objects:\n  - {name: ground, layer: stage, polygon: [[0, 0], [3.2, 0], [3.2, 0.25], [0, 0.25]]}\n"
       "actors:\n"
       "  - name: general\n    puppet: " << puppets << "general/puppet.yaml\n    layer: stage\n    keyframes:\n"
       "      - {t: 0, x: 2.6, y: 0.62}\n      - {t: " << generalEnd << ", x: 2.9, y: 0.62}\n"
       "  - name: lady\n    puppet: " << puppets << "lady/puppet.yaml\n    layer: stage\n    keyframes:\n"
       "      - {t: 0, x: " << ladyStart << ", y: 0.56, facing: right}\n      - {t: 1.5, x: " << ladyStart << ", y: 0.56}\n"
       "      - {t: 3.5, x: 1.9, y: 0.56}\n"
       "  - name: scholar\n    puppet: " << puppets << "scholar/puppet.yaml\n    layer: stage\n    draw_order: 1\n"
    << scholarExtra << "    keyframes:\n      - {t: 0, x: 0.4, y: 0.6}\n      - {t: 3.5, x: 1.45, y: 0.6}\n"
       "pattern:\n  stride: 0.7\n  groups:\n"
       "    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}\n"
       "    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}\n"
       "planner: {seed: 5, step: 0.05, iterations: 20000, restarts: 2}\n";
  return dir + "/cast.yaml";
}

Status buildCast(const std::string& scene, const std::string& outDir, std::vector<StageOutcome>& outcomes, int jobs = 1) {
  return legs_testing::buildThroughLegs(scene, outDir, outcomes, jobs);
}

const json& actorEntry(const json& motion, const std::string& name) {
  for (const json& a : motion["actors"])
    if (a["actor"] == name) return a;
  static const json none;
  ADD_FAILURE() << "no actor " << name;
  return none;
}

// Frames (by time) where any part of one actor overlaps any part of the other.
std::vector<double> overlapTimes(const json& a, const json& b) {
  std::vector<double> times;
  const size_t n = std::min(a["frames"].size(), b["frames"].size());
  for (size_t i = 0; i < n; ++i) {
    bool overlap = false;
    for (auto& [partA, outlineA] : a["frames"][i]["parts"].items())
      for (auto& [partB, outlineB] : b["frames"][i]["parts"].items())
        overlap = overlap || polygonsOverlap(polygonOf(outlineA), polygonOf(outlineB));
    if (overlap) times.push_back(a["frames"][i]["t"].get<double>());
  }
  return times;
}

std::vector<std::string> notesOf(const std::vector<StageOutcome>& outcomes, const std::string& stage) {
  for (const StageOutcome& o : outcomes)
    if (o.stage == stage) return o.notes;
  return {};
}

bool hasNote(const std::vector<std::string>& notes, const std::string& text) {
  for (const std::string& n : notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

TEST(Cast, WithoutAvoidTheScholarWalksIntoTheLadyWithItHeNeverTouchesHer) {
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  Status free = buildCast(writeCastScene(dir, ""), dir + "/free", outcomes);
  ASSERT_TRUE(free.isOk()) << free.message();
  const json freeMotion = json::parse(readAll(dir + "/free/motion.json"));
  ASSERT_EQ(freeMotion["actors"].size(), 3u);
  EXPECT_FALSE(overlapTimes(actorEntry(freeMotion, "scholar"), actorEntry(freeMotion, "lady")).empty())
      << "the scene must make them meet, or the test shows nothing";

  Status avoided = buildCast(writeCastScene(dir, "    avoid: [lady]\n"), dir + "/avoid", outcomes);
  ASSERT_TRUE(avoided.isOk()) << avoided.message();
  const json motion = json::parse(readAll(dir + "/avoid/motion.json"));
  const json& scholar = actorEntry(motion, "scholar");
  const json& lady = actorEntry(motion, "lady");
  const std::vector<double> touching = overlapTimes(scholar, lady);
  EXPECT_TRUE(touching.empty()) << "they overlap first at t = " << touching.front();
  EXPECT_TRUE(hasNote(notesOf(outcomes, "legs"), "scholar keeps clear of lady"));
  // Every actor went through the legs stage (its walking figures are in its entry).
  for (const json& a : motion["actors"]) EXPECT_TRUE(a["walk"].contains("lower_foot_on_surface")) << a["actor"];
  // He still reaches his key frames on time: x at t = 0 and t = 3.5 as written.
  EXPECT_NEAR(scholar["frames"].front()["q"][0].get<double>(), 0.4, 1e-9);
  EXPECT_NEAR(scholar["frames"].back()["q"][0].get<double>(), 1.45, 1e-9);
  EXPECT_NEAR(scholar["frames"].back()["t"].get<double>(), 3.5, 1e-9);
  // The lady (planned first) is the same with or without his avoid.
  EXPECT_EQ(lady.dump(), actorEntry(freeMotion, "lady").dump());
}

TEST(Cast, EditingOneActorKeepsTheOthersCachedAndTheAvoidersFollow) {
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  const std::string out = dir + "/out";
  ASSERT_TRUE(buildCast(writeCastScene(dir, "    avoid: [lady]\n"), out, outcomes).isOk());

  // The general's edit: only he is planned, timed and stood again.
  ASSERT_TRUE(buildCast(writeCastScene(dir, "    avoid: [lady]\n", 3.2), out, outcomes).isOk());
  const auto primary = notesOf(outcomes, "primary"), secondary = notesOf(outcomes, "secondary"),
             legs = notesOf(outcomes, "legs");
  EXPECT_TRUE(hasNote(primary, "lady phase 1 of 2 reused")) << ::testing::PrintToString(primary);
  EXPECT_TRUE(hasNote(primary, "scholar phase 1 of 1 reused"));
  EXPECT_TRUE(hasNote(primary, "general phase 1 of 1 planned"));
  EXPECT_TRUE(hasNote(secondary, "lady trajectory reused")) << ::testing::PrintToString(secondary);
  EXPECT_TRUE(hasNote(secondary, "scholar trajectory reused"));
  EXPECT_FALSE(hasNote(secondary, "general trajectory reused"));
  EXPECT_TRUE(hasNote(legs, "lady legs reused")) << ::testing::PrintToString(legs);
  EXPECT_TRUE(hasNote(legs, "scholar legs reused"));
  EXPECT_FALSE(hasNote(legs, "general legs reused"));

  // The lady's edit: she and the scholar, who avoids her, are redone; the general is kept.
  ASSERT_TRUE(buildCast(writeCastScene(dir, "    avoid: [lady]\n", 3.2, 1.15), out, outcomes).isOk());
  const auto legs2 = notesOf(outcomes, "legs"), secondary2 = notesOf(outcomes, "secondary");
  EXPECT_TRUE(hasNote(legs2, "general legs reused")) << ::testing::PrintToString(legs2);
  EXPECT_FALSE(hasNote(legs2, "lady legs reused"));
  EXPECT_FALSE(hasNote(legs2, "scholar legs reused"));
  EXPECT_TRUE(hasNote(secondary2, "scholar trajectory reused"));  // his own path did not change
  const json motion = json::parse(readAll(out + "/motion.json"));
  EXPECT_TRUE(overlapTimes(actorEntry(motion, "scholar"), actorEntry(motion, "lady")).empty());
}

TEST(Cast, TheSameBytesWithOneJobOrTwo) {
  const std::string dir = makeTempDir();
  const std::string scene = writeCastScene(dir, "    avoid: [lady]\n");
  std::vector<StageOutcome> outcomes;
  ASSERT_TRUE(buildCast(scene, dir + "/one", outcomes, 1).isOk());
  ASSERT_TRUE(buildCast(scene, dir + "/two", outcomes, 2).isOk());
  for (const char* file : {"motion.json", "trajectory.json", "trajectory-lady.json", "trajectory-scholar.json",
                           "legs/lady.json", "primary/plan.json", "primary/lady-phase-00.json"}) {
    const std::string a = readAll(dir + "/one/" + file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, readAll(dir + "/two/" + file)) << file;
  }
}

}  // namespace
}  // namespace sp
