// The lady's and the general's props and dangling parts (issue 14) end to end: read from the
// puppet file, kept through scene.json, built through the legs stage in a small scene; the
// dangling part swings inside its limits, the prop stays fixed in the hand, and no part of
// theirs overlaps a same-layer obstacle in motion.json (plain geometry on the file's outlines).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "formats/motion_file.h"
#include "legs_test_support.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/legs/legs_stage.h"
#include "stages/parse/parse_stage.h"
#include "stages/parse/puppet_parser.h"
#include "stages/primary/primary_stage.h"
#include "stages/secondary/secondary_stage.h"

namespace sp {
namespace {

using json = nlohmann::json;
using legs_testing::polygonOf;
using legs_testing::polygonsOverlap;
using legs_testing::sourceDir;

struct Extras {
  const char* puppet;
  const char* prop;
  const char* holder;  // the part of the joint holding the prop
  const char* dangling;
};

class ShippedPuppetExtras : public ::testing::TestWithParam<Extras> {};

TEST_P(ShippedPuppetExtras, AreReadAndKeptThroughSceneJson) {
  RealFileSystem fs;
  ParseDeps deps;
  auto puppet = parsePuppetFile(fs, sourceDir() + "/puppets/" + GetParam().puppet + "/puppet.yaml", deps);
  ASSERT_TRUE(puppet.isOk()) << puppet.status().message();
  EXPECT_EQ(puppet->joints.size(), 10u);  // still a valid ten-joint puppet
  ASSERT_EQ(puppet->props.size(), 1u);
  ASSERT_EQ(puppet->dangling.size(), 1u);
  EXPECT_EQ(puppet->props[0].part.name, GetParam().prop);
  EXPECT_EQ(puppet->props[0].joint, 4);
  EXPECT_TRUE(puppet->props[0].part.fromImage);
  EXPECT_GE(puppet->props[0].part.outline.size(), 3u);
  EXPECT_EQ(puppet->dangling[0].part.name, GetParam().dangling);
  EXPECT_GT(puppet->dangling[0].pendulum.length, 0);
  EXPECT_LT(puppet->dangling[0].minAngle, 0);
  EXPECT_GT(puppet->dangling[0].maxAngle, 0);
  Scene scene;
  Actor actor;
  actor.puppet = *puppet;
  scene.actors.push_back(actor);
  auto back = sceneFromJson(sceneToJson(scene));
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(sceneToJson(*back), sceneToJson(scene));
  EXPECT_EQ(back->actors[0].puppet.dangling[0].part.outline, puppet->dangling[0].part.outline);
}

TEST_P(ShippedPuppetExtras, SwingAndStayClearInASmallScene) {
  const std::string dir = testing::makeTempDir();
  std::vector<StageOutcome> outcomes;
  const std::string scene = sourceDir() + "/tests/assets/extras/" + GetParam().puppet + "-walk.yaml";
  Status status = legs_testing::buildThroughLegs(scene, dir, outcomes);
  ASSERT_TRUE(status.isOk()) << status.message();

  RealFileSystem rfs;
  ParseDeps deps;
  auto puppet = parsePuppetFile(rfs, sourceDir() + "/puppets/" + GetParam().puppet + "/puppet.yaml", deps);
  ASSERT_TRUE(puppet.isOk());
  const ExtraPart& dangling = puppet->dangling[0];

  json motion = json::parse(testing::readAll(dir + "/motion.json"))["actors"][0];
  ASSERT_FALSE(motion["frames"].empty());
  std::vector<Polygon> obstacles;
  for (auto& o : motion["obstacles"])
    for (auto& outline : o["outlines"]) obstacles.push_back(polygonOf(outline));
  ASSERT_FALSE(obstacles.empty());
  double lowest = 1e9, highest = -1e9;
  double firstGap = -1;
  long overlaps = 0;
  for (auto& frame : motion["frames"]) {
    ASSERT_TRUE(frame.contains("dangling"));
    const double angle = frame["dangling"][GetParam().dangling].get<double>();
    EXPECT_GE(angle, dangling.minAngle - 1e-9);
    EXPECT_LE(angle, dangling.maxAngle + 1e-9);
    lowest = std::min(lowest, angle), highest = std::max(highest, angle);
    const json& parts = frame["parts"];
    ASSERT_TRUE(parts.contains(GetParam().prop));
    ASSERT_TRUE(parts.contains(GetParam().dangling));
    // The prop moves with the hand: its points' mean keeps its distance to the holder's (a mean,
    // since a frame facing left lists a mirrored outline's points in reverse).
    auto mean = [](const Polygon& p) {
      Eigen::Vector2d sum(0, 0);
      for (const Eigen::Vector2d& v : p) sum += v;
      return Eigen::Vector2d(sum / static_cast<double>(p.size()));
    };
    const double gap = (mean(polygonOf(parts[GetParam().prop])) - mean(polygonOf(parts[GetParam().holder]))).norm();
    if (firstGap < 0) firstGap = gap;
    EXPECT_NEAR(gap, firstGap, 1e-9);
    for (auto& [name, outline] : parts.items())
      for (const Polygon& obstacle : obstacles) overlaps += polygonsOverlap(polygonOf(outline), obstacle);
  }
  EXPECT_EQ(overlaps, 0);
  // Walking, stopping and turning make it swing (by more than a few degrees).
  EXPECT_GT(highest - lowest, 3 * M_PI / 180) << lowest << " .. " << highest;
  EXPECT_EQ(motion["stats"]["dangling"]["frames_with_contact"], 0);
  auto read = motionFileFromJson(testing::readAll(dir + "/motion.json"));
  ASSERT_TRUE(read.isOk()) << read.status().message();
  ASSERT_EQ(read->actors[0].dangling.size(), motion["frames"].size());
  EXPECT_EQ(read->actors[0].dangling[3].at(GetParam().dangling), motion["frames"][3]["dangling"][GetParam().dangling].get<double>());
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedPuppetExtras,
                         ::testing::Values(Extras{"lady", "fan", "near_forearm", "hair_ribbon"},
                                           Extras{"general", "sword", "near_forearm", "helmet_tassel"}),
                         [](const ::testing::TestParamInfo<Extras>& info) { return std::string(info.param.puppet); });

}  // namespace
}  // namespace sp
