// Issue 13, "a solved plan always makes a film": the pocket (scenes/pocket.yaml and its small
// golden variant), whose way out under a lintel is lower than the scholar's hat. The planner's
// path ducks under it; sampled at the frames it cut the corners of the duck and the build stopped
// in secondary. Built through legs, every frame is free of the rock and the ground, part by part
// (plain geometry on motion.json's own outlines), the hat is under the lintel while he passes it,
// and the bytes are the same twice.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "formats/trajectory_file.h"
#include "legs_test_support.h"

namespace sp {
namespace {

using json = nlohmann::json;
using legs_testing::polygonOf;
using legs_testing::polygonsOverlap;
using testing::makeTempDir;
using testing::readAll;

constexpr double kLintelLeft = 1.2, kLintelRight = 1.5, kLintelUnderside = 0.97;  // as in the scene

class Pocket : public ::testing::TestWithParam<const char*> {
 protected:
  std::string scene() const { return legs_testing::sourceDir() + "/" + GetParam(); }
};

TEST_P(Pocket, BuildsThroughLegsWithEveryFrameClearOfTheRockAndTheHatUnderTheLintel) {
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  Status status = legs_testing::buildThroughLegs(scene(), dir, outcomes);
  ASSERT_TRUE(status.isOk()) << status.message();

  // The scene still asks for what it is meant to: the planner's path only passes once retimed.
  auto trajectory = trajectoryFromJson(readAll(dir + "/trajectory.json"));
  ASSERT_TRUE(trajectory.isOk()) << trajectory.status().message();
  ASSERT_EQ(trajectory->stats.smoothing.size(), 1u);
  EXPECT_NE(trajectory->stats.smoothing[0].find("retimed"), std::string::npos) << trajectory->stats.smoothing[0];

  const json motion = json::parse(readAll(dir + "/motion.json"))["actors"][0];
  std::vector<std::pair<std::string, Polygon>> obstacles;
  for (auto& obstacle : motion["obstacles"])
    for (auto& outline : obstacle["outlines"]) obstacles.emplace_back(obstacle["name"], polygonOf(outline));
  ASSERT_EQ(obstacles.size(), 2u);  // the ground and the rock
  long overlaps = 0, underLintel = 0;
  double standingHat = 0, hatUnderLintel = 0;
  for (auto& frame : motion["frames"]) {
    for (auto& [part, points] : frame["parts"].items())
      for (auto& [name, outline] : obstacles)
        if (polygonsOverlap(polygonOf(points), outline)) {
          ++overlaps;
          ADD_FAILURE() << part << " overlaps " << name << " at t = " << frame["t"];
        }
    const Polygon hat = polygonOf(frame["parts"]["torso_head"]);
    double top = 0;
    for (auto& p : hat) top = std::max(top, p.y());
    if (frame["t"].get<double>() == 0) standingHat = top;
    const double pelvisX = frame["q"][0].get<double>();
    if (pelvisX > kLintelLeft && pelvisX < kLintelRight) {
      ++underLintel;
      hatUnderLintel = std::max(hatUnderLintel, top);
    }
  }
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(motion["stats"]["frames_with_leg_contact"], 0);
  EXPECT_GT(standingHat, kLintelUnderside) << "the way out should be lower than the standing hat";
  EXPECT_GE(underLintel, 2);
  EXPECT_LT(hatUnderLintel, kLintelUnderside) << "he ducks while he passes under the lintel";
}

TEST(PocketSmall, GivesTheSameBytesTwice) {
  const std::string scene = legs_testing::sourceDir() + "/tests/golden/scenes/pocket.yaml";
  const std::string dir = makeTempDir();
  std::vector<StageOutcome> outcomes;
  ASSERT_TRUE(legs_testing::buildThroughLegs(scene, dir + "/a", outcomes).isOk());
  ASSERT_TRUE(legs_testing::buildThroughLegs(scene, dir + "/b", outcomes).isOk());
  for (const char* file : {"/trajectory.json", "/motion.json"}) {
    const std::string a = readAll(dir + "/a" + file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, readAll(dir + "/b" + file)) << file;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Pocket, ::testing::Values("scenes/pocket.yaml", "tests/golden/scenes/pocket.yaml"));

}  // namespace
}  // namespace sp
