// The legs stage end to end, through the engine on the shipped scenes: no leg ever overlaps a
// same-layer obstacle in motion.json (checked with plain geometry on the file's own outlines),
// the stage is cached, and its output is byte-identical run to run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "formats/motion_file.h"
#include "legs_test_support.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/legs/ground_surface.h"
#include "stages/legs/legs_stage.h"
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

Status buildLegs(const std::string& sceneName, const std::string& outDir, std::vector<StageOutcome>& outcomes) {
  return legs_testing::buildThroughLegs(legs_testing::sourceDir() + "/scenes/" + sceneName + ".yaml", outDir, outcomes);
}

class ShippedSceneLegs : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedSceneLegs, NoLegEverOverlapsASameLayerObstacle) {
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  Status status = buildLegs(GetParam(), dir, outcomes);
  ASSERT_TRUE(status.isOk()) << status.message();
  const json file = json::parse(readAll(dir + "/motion.json"));
  ASSERT_EQ(file["format"], kMotionFormat);
  const json& motion = file["actors"][0];
  ASSERT_FALSE(motion["obstacles"].empty());
  const std::vector<std::string> legParts{"near_thigh", "near_shin", "far_thigh", "far_shin"};
  long overlaps = 0;
  for (auto& frame : motion["frames"])
    for (auto& part : legParts) {
      ASSERT_TRUE(frame["parts"].contains(part)) << part;
      const Polygon outline = polygonOf(frame["parts"][part]);
      for (auto& obstacle : motion["obstacles"])
        for (auto& o : obstacle["outlines"])
          if (polygonsOverlap(outline, polygonOf(o))) {
            ++overlaps;
            ADD_FAILURE() << GetParam() << ": " << part << " overlaps " << obstacle["name"] << " at t = " << frame["t"];
          }
    }
  EXPECT_EQ(overlaps, 0);
  const json& stats = motion["stats"];
  EXPECT_EQ(stats["frames_with_leg_contact"], 0);
  std::cout << GetParam() << ": " << stats.dump() << "\n";
  for (auto& o : outcomes)
    if (o.stage == "legs") {
      ASSERT_EQ(o.notes.size(), 2u);
      EXPECT_NE(o.notes[0].find("mean BFS depth"), std::string::npos) << o.notes[0];
      EXPECT_NE(o.notes[1].find("walk: lower foot within 1 cm"), std::string::npos) << o.notes[1];
      std::cout << GetParam() << ": " << o.notes[1] << "\n";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedSceneLegs, ::testing::Values("bridge", "boiler", "terrain"));

// The terrain scene (the paper's Figure 9c): the pendulum legs meet the ground, the search
// bends them, and on the step (x > 2.0) the knees are bent while no foot sinks in.
TEST(LegsStage, TerrainKneesBendOnTheStep) {
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  Status status = buildLegs("terrain", dir, outcomes);
  ASSERT_TRUE(status.isOk()) << status.message();
  const json motion = json::parse(readAll(dir + "/motion.json"))["actors"][0];
  EXPECT_GT(motion["stats"]["frames_corrected"].get<long>(), 20);
  double deepestKneeOnStep = 0;
  for (auto& frame : motion["frames"]) {
    const json& q = frame["q"];
    if (q[0].get<double>() < 2.05) continue;
    deepestKneeOnStep = std::min({deepestKneeOnStep, q[configIndexOfJoint(8)].get<double>(),
                                  q[configIndexOfJoint(10)].get<double>()});
  }
  EXPECT_LT(deepestKneeOnStep, -10 * M_PI / 180) << "knees should bend on the step";
}

TEST(LegsStage, OnTheBridgesFallingDeckASteppingFootSettlesOntoItsRest) {
  // Past the top of the deck a toe-down foot stepping along its path comes down over the
  // falling side: held, it rests on the surface itself, up to 8 mm below the level its path
  // ended at. On legs-11 the leg jumped onto that rest within a millisecond of landing (at
  // 5.14 s: 3.6 deg of thigh, 5.8 deg of knee), the largest leg second differences of the walk
  // there: 0.185 and 0.154 rad/frame^2 at the landings of 5.14 and 5.71 s, 5 over 0.12 in all.
  // The leg now settles onto the rest over the puppet's landing time (legs-12).
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  Status status = buildLegs("bridge", dir, outcomes);
  ASSERT_TRUE(status.isOk()) << status.message();
  const json frames = json::parse(readAll(dir + "/motion.json"))["actors"][0]["frames"];
  auto secondDifference = [&](size_t i) {  // the largest of the four leg joints' at frame i
    double most = 0;
    for (int joint = 7; joint <= 10; ++joint) {
      const size_t d = static_cast<size_t>(configIndexOfJoint(joint));
      most = std::max(most, std::fabs(frames[i + 1]["q"][d].get<double>() - 2 * frames[i]["q"][d].get<double>() +
                                      frames[i - 1]["q"][d].get<double>()));
    }
    return most;
  };
  long over = 0;
  double atLandings = 0;  // frames 128-130 and 142-144, around the two landings on the falling deck
  for (size_t i = 1; i + 1 < frames.size(); ++i) {
    const double d = secondDifference(i);
    if (d > 0.12) ++over;
    if ((i >= 128 && i <= 130) || (i >= 142 && i <= 144)) atLandings = std::max(atLandings, d);
  }
  EXPECT_LE(atLandings, 0.1);
  EXPECT_LE(over, 3);
}

// Builds `sceneName` through legs and expects its first actor's walking figures (motion.json
// `walk`) to meet every target of issue 13; returns that actor's entry.
json walkWithinTheIssuesTargets(const std::string& sceneName) {
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  Status status = buildLegs(sceneName, dir, outcomes);
  EXPECT_TRUE(status.isOk()) << status.message();
  if (!status.isOk()) return json::object();
  const json motion = json::parse(readAll(dir + "/motion.json"))["actors"][0];
  const json& walk = motion["walk"];
  SCOPED_TRACE(sceneName + ": " + walk.dump());
  EXPECT_GE(walk["lower_foot_on_surface"].get<double>(), 0.9);
  EXPECT_LE(walk["lower_foot_clearance_p95"].get<double>(), 0.01);
  EXPECT_LE(walk["planted_slip_p95"].get<double>(), 0.004);
  EXPECT_LE(walk["thigh_correlation"].get<double>(), -0.3);
  EXPECT_GE(walk["near_thigh_range"].get<double>(), 15 * M_PI / 180);
  EXPECT_LE(walk["leg_second_difference_p99"].get<double>(), 0.08);
  EXPECT_LE(walk["pelvis_step_ratio_p99"].get<double>(), 0.5);
  return motion;
}

TEST(LegsStage, TheScholarWalksDownTheShippedStairsWithoutCrouchingAndWithinTheIssuesTargets) {
  // Issue 13 on scenes/stairs.yaml at its steady `walk` pace. legs-17 held the pelvis over the
  // lowest point within 12 cm of it, so going down it sank to the next tread before any step
  // could land there, and the feet landed toe on the nose of the tread above: the scholar went
  // down crouched, both thighs forward and a knee within 5 deg of its stop in 32 of the 57
  // frames over the flights down (j7/j9 correlation -0.22 there, -0.12 over the walk; leg 2nd
  // diff p99 0.081), and planted feet hung by the toe over a nose, up to 5 cm over the tread
  // below (7 foot-frames mid-stance). legs-19: 4 frames, -0.42 there, -0.49 over the walk, 0.059, none.
  const json motion = walkWithinTheIssuesTargets("stairs");
  ASSERT_FALSE(motion.empty());
  // Over the flights down (the pelvis from the landing's edge at x = 1.9 to the foot of the
  // stairs at 2.5): the knees clear of their stops, the thighs in opposition.
  const Scene scene = legs_testing::shippedScene("stairs");
  const Puppet& puppet = scene.actors[0].puppet;
  const int near = configIndexOfJoint(7), far = configIndexOfJoint(9);
  std::vector<double> nearThigh, farThigh;
  long nearStop = 0;
  for (const json& frame : motion["frames"]) {
    const std::vector<double> q = frame["q"].get<std::vector<double>>();
    if (q[0] < 1.9 || q[0] > 2.5) continue;
    nearThigh.push_back(q[static_cast<size_t>(near)]);
    farThigh.push_back(q[static_cast<size_t>(far)]);
    for (int knee : {8, 10})
      if (q[static_cast<size_t>(configIndexOfJoint(knee))] < puppet.joint(knee).minAngle + 5 * M_PI / 180) {
        ++nearStop;
        break;
      }
  }
  ASSERT_GT(nearThigh.size(), 40u);
  EXPECT_LE(legs_testing::correlation(nearThigh, farThigh), -0.3);
  EXPECT_LE(nearStop, 10);
  // A planted foot rests on its tread: none hooked on a nose with its toe, hanging over the tread
  // below (the frames at either end of a stance, its soft landing and lift-off, may rise a little).
  const GroundSurface surface(sameLayerObstacles(scene, "stage"));
  const std::vector<int> planted = motion["stats"]["planted_feet"].get<std::vector<int>>();
  const json& frames = motion["frames"];
  ASSERT_EQ(planted.size(), frames.size());
  long hanging = 0;
  for (size_t i = 0; i < frames.size(); ++i)
    for (int leg = 0; leg < 2; ++leg) {
      auto plantedAt = [&](size_t j) { return (planted[j] >> leg & 1) != 0; };
      if (i == 0 || i + 1 == frames.size() || !plantedAt(i - 1) || !plantedAt(i) || !plantedAt(i + 1)) continue;
      double lowest = 1;
      for (const json& p : frames[i]["parts"][leg == 0 ? "near_shin" : "far_shin"]) {
        const double x = p[0].get<double>(), y = p[1].get<double>();
        if (auto h = surface.heightBelow(x, y + 0.05)) lowest = std::min(lowest, y - *h);
      }
      if (lowest > 0.01) ++hanging;
    }
  EXPECT_EQ(hanging, 0);
}

TEST(LegsStage, TheScholarWalksTheShippedTerrainWithinTheIssuesTargets) {
  // Issue 13 on scenes/terrain.yaml (two rocks, then an 11 cm step). legs-20: leg 2nd diff p99
  // 0.109 (the foot walked into the riser's face and jumped onto the tread at the landing; a
  // step set down beside the other foot before the first rock, then forced up onto it), planted
  // slip p95 3.8 mm, a planted foot sliding up to 12 mm a frame onto the last key frame's pose.
  // legs-21: the puppet hops up the step (raiseOverRiser), no landing is moved behind the hip, a
  // step that would miss the key steps lands on the key frame's foothold: 0.069, 2.7 mm.
  const json motion = walkWithinTheIssuesTargets("terrain");
  ASSERT_FALSE(motion.empty());
  EXPECT_EQ(motion["stats"]["frames_with_leg_contact"], 0);
  // Over the last second, onto the key frame's pose (j7 40, j8 -80 on both legs at t = 9 s): a
  // planted foot's lowest point (as the walk's slip measures it) moves at most 4 mm a frame.
  const json& frames = motion["frames"];
  const std::vector<int> planted = motion["stats"]["planted_feet"].get<std::vector<int>>();
  ASSERT_EQ(planted.size(), frames.size());
  double largest = 0;
  for (int leg = 0; leg < 2; ++leg)
    for (size_t i = frames.size() - 25; i < frames.size(); ++i) {
      if ((planted[i - 1] & planted[i]) >> leg & 1) {
        const json& was = frames[i - 1]["parts"][leg == 0 ? "near_shin" : "far_shin"];
        const json& now = frames[i]["parts"][leg == 0 ? "near_shin" : "far_shin"];
        size_t lowest = 0;
        for (size_t v = 0; v < was.size(); ++v)
          if (was[v][1].get<double>() < was[lowest][1].get<double>()) lowest = v;
        largest = std::max(largest, std::hypot(now[lowest][0].get<double>() - was[lowest][0].get<double>(),
                                               now[lowest][1].get<double>() - was[lowest][1].get<double>()));
      }
    }
  EXPECT_LE(largest, 0.004);
}

TEST(LegsStage, IsCachedAndGivesTheSameBytesInAFreshFolder) {
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  ASSERT_TRUE(buildLegs("terrain", dir + "/a", outcomes).isOk());
  const std::string first = readAll(dir + "/a/motion.json");
  ASSERT_FALSE(first.empty());
  ASSERT_TRUE(buildLegs("terrain", dir + "/a", outcomes).isOk());
  for (auto& o : outcomes)
    if (o.stage == "legs") {
      EXPECT_FALSE(o.ran) << o.reason;
    }
  ASSERT_TRUE(buildLegs("terrain", dir + "/b", outcomes).isOk());
  EXPECT_EQ(readAll(dir + "/b/motion.json"), first);
  // A damaged output is rebuilt.
  { std::ofstream f(dir + "/a/motion.json"); f << "{}"; }
  ASSERT_TRUE(buildLegs("terrain", dir + "/a", outcomes).isOk());
  EXPECT_EQ(readAll(dir + "/a/motion.json"), first);
}

}  // namespace
}  // namespace sp
