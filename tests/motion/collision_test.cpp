// FK of the scholar against hand computation, layer filtering and concave collisions.
#include <gtest/gtest.h>

#include <cmath>

#include "stages/parse/puppet_parser.h"
#include "motion/configuration_validator.h"
#include "tests/primary/test_scenes.h"

namespace sp {
namespace {

using sp::testing::shippedScene;

Polygon square(double cx, double cy, double h) {
  return {{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}};
}

// A U opening upward: outer 0..1 x 0..1, notch 0.3..0.7 x 0.3..1.
const Polygon kU{{0, 0}, {1, 0}, {1, 1}, {0.7, 1}, {0.7, 0.3}, {0.3, 0.3}, {0.3, 1}, {0, 1}};

TEST(Triangulate, ConcaveUCoveredExactlyByCounterClockwiseTriangles) {
  auto triangles = triangulatePolygon(kU);
  ASSERT_EQ(triangles.size(), 6u);  // n - 2
  double area = 0;
  for (auto& t : triangles) {
    double a = signedDoubleArea({t[0], t[1], t[2]});
    EXPECT_GT(a, 0);
    area += a;
  }
  EXPECT_NEAR(area, signedDoubleArea(kU), 1e-12);  // 2 x (1 - 0.4 * 0.7)
  // Clockwise input gives the same cover.
  auto reversed = triangulatePolygon(Polygon(kU.rbegin(), kU.rend()));
  EXPECT_EQ(reversed.size(), 6u);
}

TEST(ConcaveCollision, InsideTheNotchIsFreeTouchingTheWallCollides) {
  Puppet none = shippedScene("bridge").actors[0].puppet;
  CollisionWorld world({{"u", kU}}, none);
  EXPECT_FALSE(world.polygonContact(square(0.5, 0.6, 0.1)));  // in the notch, clear of both walls
  EXPECT_EQ(world.polygonContact(square(0.5, 0.25, 0.02)).value_or(""), "u");  // sits in the U's floor
  EXPECT_EQ(world.polygonContact(square(0.69, 0.6, 0.02)).value_or(""), "u");  // overlaps the right wall
  EXPECT_EQ(world.polygonContact(square(0.15, 0.5, 0.01)).value_or(""), "u");  // fully inside the left wall
  EXPECT_FALSE(world.polygonContact(square(1.2, 0.5, 0.1)));                  // outside
}

TEST(ScholarKinematics, RestPoseAndRaisedArmMatchHandComputation) {
  // The scholar in the explicit form, whose outline points are written by hand.
  RealFileSystem fs;
  ParseDeps deps;
  auto parsed = parsePuppetFile(fs, "tests/assets/explicit-scholar/puppet.yaml", deps);
  ASSERT_TRUE(parsed.isOk()) << parsed.status().message();
  Puppet p = *parsed;
  Kinematics k(p);
  Configuration q = restConfiguration(p, 1.0, 1.0);
  // Torso pivot (0, 0.08) above the pelvis; the near shoulder (0.005, 0.19) on the torso.
  auto shoulder = k.pivotWorld(q, 3);
  EXPECT_NEAR(shoulder.x(), 1.005, 1e-12);
  EXPECT_NEAR(shoulder.y(), 1.27, 1e-12);
  // Hand tip: forearm outline point (0, -0.23) below the elbow (0, -0.17).
  auto outlines = k.worldOutlines(q);
  EXPECT_NEAR(outlines[3][5].x(), 1.005, 1e-12);
  EXPECT_NEAR(outlines[3][5].y(), 1.27 - 0.17 - 0.23, 1e-12);
  // Raise the near upper arm by 90 deg (counter-clockwise): the arm points along +x.
  q[configIndexOfJoint(3)] = M_PI / 2;
  outlines = k.worldOutlines(q);
  EXPECT_NEAR(outlines[3][5].x(), 1.005 + 0.4, 1e-12);
  EXPECT_NEAR(outlines[3][5].y(), 1.27, 1e-12);
  // Turning the pelvis by theta turns everything about the pelvis.
  q = restConfiguration(p, 1.0, 1.0);
  q[2] = M_PI / 2;
  EXPECT_NEAR(k.pivotWorld(q, 3).x(), 1.0 - 0.27, 1e-12);
  EXPECT_NEAR(k.pivotWorld(q, 3).y(), 1.0 + 0.005, 1e-12);
}

// A part dipped into a floor: the penetration partPenetration gives is that of a touching pair of
// triangles, at most the dip; lifted by a little less than it the part still touches, lifted by
// the dip it is free.
TEST(PartPenetration, ABootDippedIntoAFloorStaysInWhileLiftedByLessThanItsDepth) {
  RealFileSystem fs;
  ParseDeps deps;
  auto parsed = parsePuppetFile(fs, "tests/assets/explicit-scholar/puppet.yaml", deps);
  ASSERT_TRUE(parsed.isOk()) << parsed.status().message();
  const Puppet& puppet = *parsed;
  const size_t boot = 7;  // joint 8, the near shin
  ASSERT_EQ(puppet.joints[boot].id, 8);
  const Configuration rest = restConfiguration(puppet, 1.0, 1.0);
  double lowest = 1e9;
  const std::vector<Polygon> outlines = Kinematics(puppet).worldOutlines(rest);
  for (auto& p : outlines[boot]) lowest = std::min(lowest, p.y());
  const double dip = 0.01;
  CollisionWorld world({{"floor", Polygon{{0, 0}, {3, 0}, {3, lowest + dip}, {0, lowest + dip}}}}, puppet);
  const double depth = world.partPenetration(boot, world.partFrames(rest)[boot]);
  EXPECT_GT(depth, 0.001);
  EXPECT_LE(depth, dip + 1e-12);
  Configuration lifted = rest;
  lifted[1] += 0.99 * depth;
  EXPECT_GE(world.partPenetration(boot, world.partFrames(lifted)[boot]), 0);
  lifted[1] = rest[1] + dip + 1e-6;
  EXPECT_LT(world.partPenetration(boot, world.partFrames(lifted)[boot]), 0);
  EXPECT_LT(world.partPenetration(0, world.partFrames(rest)[0]), 0);  // the pelvis is far above it
  // Its reach: the farthest outline point from the knee.
  double reach = 0;
  for (auto& p : puppet.joints[boot].part.outline) reach = std::max(reach, p.norm());
  EXPECT_DOUBLE_EQ(world.partReach(boot), reach);
}

TEST(LayerFiltering, OnlyTheActorsLayerCollides) {
  Scene scene = shippedScene("bridge");
  const Actor& actor = scene.actors[0];
  CollisionWorld world(scene, actor.layer, actor.puppet);
  std::vector<std::string> names;
  for (auto& o : world.obstacles()) names.push_back(o.name);
  EXPECT_EQ(names, (std::vector<std::string>{"ground_left", "ground_right", "bridge"}));
  ConfigurationValidator validator(world, scene.screen.size);
  // Standing in front of the willow (layer "trees") is free.
  Configuration inWillow = restConfiguration(actor.puppet, 2.6, 0.8);
  EXPECT_TRUE(world.kinematics().worldOutlines(inWillow).size() == 10);
  EXPECT_EQ(validator.explain(inWillow), "");
  // The same pose sunk into the bridge's deck collides with the bridge.
  Configuration inBridge = restConfiguration(actor.puppet, 1.6, 0.6);
  EXPECT_NE(validator.explain(inBridge).find("touches 'bridge'"), std::string::npos) << validator.explain(inBridge);
}

TEST(Validator, JointLimitsAndScreen) {
  Scene scene = shippedScene("bridge");
  const Actor& actor = scene.actors[0];
  CollisionWorld world(scene, actor.layer, actor.puppet);
  ConfigurationValidator validator(world, scene.screen.size);
  Configuration q = restConfiguration(actor.puppet, 0.5, 0.8);
  EXPECT_TRUE(validator.valid(q));
  q[configIndexOfJoint(4)] = -0.5;  // forearm limit is -10 deg
  EXPECT_NE(validator.explain(q).find("joint 4"), std::string::npos);
  q = restConfiguration(actor.puppet, 3.3, 0.8);
  EXPECT_NE(validator.explain(q).find("outside the screen"), std::string::npos);
}

}  // namespace
}  // namespace sp
