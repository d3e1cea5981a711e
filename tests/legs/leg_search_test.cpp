// Collision correction of section 5.2: a leg pushed into a floor ends on the nearest free pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pipeline/kinematics.h"
#include "stages/legs/leg_search.h"
#include "legs_test_support.h"

namespace sp {
namespace {

using legs_testing::shippedScene;

constexpr double kFloorTop = 0.30;

NamedPolygons floorAt(double top) { return {{"floor", Polygon{{0, 0}, {3.2, 0}, {3.2, top}, {0, top}}}}; }

// Lowest point of a joint's part at q.
double lowestPoint(const Kinematics& kinematics, const Configuration& q, int jointId) {
  const Polygon outline = kinematics.worldOutlines(q)[static_cast<size_t>(jointId - 1)];
  double lowest = outline.front().y();
  for (auto& p : outline) lowest = std::min(lowest, p.y());
  return lowest;
}

TEST(LegSearch, FindsTheScholarsTwoLegs) {
  auto legs = legsOfPuppet(shippedScene("bridge").actors[0].puppet);
  ASSERT_TRUE(legs.isOk());
  ASSERT_EQ(legs->size(), 2u);
  EXPECT_EQ((*legs)[0].thigh, 7);
  EXPECT_EQ((*legs)[0].shin, 8);
  EXPECT_EQ((*legs)[1].thigh, 9);
  EXPECT_EQ((*legs)[1].shin, 10);
}

TEST(LegSearch, OnlyTheLegsOwnPartsCollide) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  // A wall through the upper body only: the leg is free even though the torso is not.
  NamedPolygons wall{{"wall", Polygon{{0.9, 0.75}, {1.1, 0.75}, {1.1, 1.2}, {0.9, 1.2}}}};
  LegCollisionChecker checker(wall, puppet, Leg{7, 8});
  EXPECT_TRUE(checker.isFree(restConfiguration(puppet, 1.0, 0.7)));
  LegCollisionChecker floor(floorAt(kFloorTop), puppet, Leg{7, 8});
  auto contact = floor.contact(restConfiguration(puppet, 1.0, 0.6));
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->obstacleName, "floor");
  EXPECT_EQ(contact->jointId, 8);
}

TEST(LegSearch, LegPushedIntoAFloorEndsOnTheNearestFreePose) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const Kinematics kinematics(puppet);
  const Leg leg{7, 8};
  LegCollisionChecker checker(floorAt(kFloorTop), puppet, leg);
  // Straight legs reach 0.32 m below the hip: with the hip at 0.60 the sole is 2 cm in the floor.
  Configuration q = restConfiguration(puppet, 1.2, 0.60);
  for (int j = 7; j <= 10; ++j) q[configIndexOfJoint(j)] = 0;
  ASSERT_LT(lowestPoint(kinematics, q, 8), kFloorTop - 0.015);
  ASSERT_FALSE(checker.isFree(q));

  LegSearchSettings settings;
  LegSearchResult r = searchFreeLegPose(checker, q, 0.0, 0.0, settings);
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.depth, 0);
  Configuration out = q;
  out[configIndexOfJoint(7)] = r.thigh;
  out[configIndexOfJoint(8)] = r.shin;
  EXPECT_TRUE(checker.isFree(out));
  // Within the joint limits.
  EXPECT_GE(r.shin, puppet.joint(8).minAngle);
  EXPECT_LE(r.shin, puppet.joint(8).maxAngle);
  EXPECT_GE(r.thigh, puppet.joint(7).minAngle);
  EXPECT_LE(r.thigh, puppet.joint(7).maxAngle);
  // The leg complies: the sole now rests on the floor, not above it by more than what one grid
  // step can lift it (0.32 m lever), nor in it.
  const double sole = lowestPoint(kinematics, out, 8);
  EXPECT_GE(sole, kFloorTop - 1e-9);
  EXPECT_LT(sole - kFloorTop, 0.32 * settings.gridStep * 1.5);

  // Brute force over the same grid: every pose nearer in BFS depth collides, and among the free
  // poses at the found depth none is closer to the preferred pose.
  double best = std::hypot(r.thigh, r.shin);
  for (int i = -r.depth; i <= r.depth; ++i)
    for (int j = -r.depth; j <= r.depth; ++j) {
      Configuration p = q;
      p[configIndexOfJoint(7)] = i * settings.gridStep;
      p[configIndexOfJoint(8)] = j * settings.gridStep;
      if (p[configIndexOfJoint(8)] > puppet.joint(8).maxAngle) continue;
      const bool free = checker.isFree(p);
      if (std::max(std::abs(i), std::abs(j)) < r.depth) {
        EXPECT_FALSE(free) << "closer free pose at depth " << std::max(std::abs(i), std::abs(j));
      } else if (free) {
        EXPECT_GE(std::hypot(p[configIndexOfJoint(7)], p[configIndexOfJoint(8)]), best - 1e-12);
      }
    }
}

TEST(LegSearch, ALegSwingingIntoAFloorStopsWhereItTouches) {
  // From a bent leg clear of the floor towards the straight leg 2 cm in it: the leg stops on
  // its way there, at the last free pose before it touches (an inelastic contact), where the
  // search would have sent it to the nearest free grid pose around the straight leg instead.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const Leg leg{7, 8};
  LegCollisionChecker checker(floorAt(kFloorTop), puppet, leg);
  Configuration q = restConfiguration(puppet, 1.2, 0.60);
  for (int j = 7; j <= 10; ++j) q[configIndexOfJoint(j)] = 0;
  ASSERT_FALSE(checker.isFree(q));
  const double fromThigh = 0.9, fromShin = -1.6;
  Configuration from = q;
  from[configIndexOfJoint(7)] = fromThigh;
  from[configIndexOfJoint(8)] = fromShin;
  ASSERT_TRUE(checker.isFree(from));

  const auto stop = stopAtContact(checker, q, fromThigh, fromShin);
  ASSERT_TRUE(stop.has_value());
  // On the straight line from the start towards the target, free, and touching just past it.
  const double f = 1 - stop->first / fromThigh;
  EXPECT_GT(f, 0.05);
  EXPECT_LT(f, 0.95);
  EXPECT_NEAR(stop->second, fromShin * (1 - f), 1e-9);
  auto at = [&](double share) {
    Configuration p = q;
    p[configIndexOfJoint(7)] = fromThigh * (1 - share);
    p[configIndexOfJoint(8)] = fromShin * (1 - share);
    return p;
  };
  EXPECT_TRUE(checker.isFree(at(f)));
  EXPECT_FALSE(checker.isFree(at(f + 2e-3)));
  for (double g = 0; g < f; g += 0.01) EXPECT_TRUE(checker.isFree(at(g))) << g;
  // No nearer the start than that: the search's answer from the same target lies beyond it.
  const LegSearchResult searched = searchFreeLegPose(checker, q, fromThigh, fromShin, {});
  ASSERT_TRUE(searched.found);
  EXPECT_GT(std::hypot(searched.thigh - fromThigh, searched.shin - fromShin),
            std::hypot(stop->first - fromThigh, stop->second - fromShin));
  // A start that touches itself gives nothing: that leg is the search's.
  EXPECT_FALSE(stopAtContact(checker, q, 0.0, 0.0).has_value());
}

TEST(LegSearch, PrefersTheFreePoseNearestThePreviousFrame) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  // A thin post through the middle of the hanging shin: the leg can step off it forwards or
  // backwards, so several free poses share the first free depth.
  Configuration q = restConfiguration(puppet, 1.2, 0.60);
  for (int j = 7; j <= 10; ++j) q[configIndexOfJoint(j)] = 0;
  const double x = 1.21, knee = 0.45;
  NamedPolygons post{{"post", Polygon{{x - 0.002, knee - 0.12}, {x + 0.002, knee - 0.12}, {x + 0.002, knee - 0.05},
                                      {x - 0.002, knee - 0.05}}}};
  LegCollisionChecker checker(post, puppet, Leg{7, 8});
  ASSERT_FALSE(checker.isFree(q));
  LegSearchSettings settings;
  settings.gridStep = 8 * M_PI / 180;  // coarse, so that the first free ring holds several poses
  const LegSearchResult first = searchFreeLegPose(checker, q, 0.0, 0.0, settings);
  ASSERT_TRUE(first.found);
  // Every free grid pose at that depth, by brute force.
  std::vector<std::pair<double, double>> ring;
  const int d = first.depth;
  for (int i = -d; i <= d; ++i)
    for (int j = -d; j <= d; ++j) {
      if (std::max(std::abs(i), std::abs(j)) != d) continue;
      Configuration p = q;
      p[configIndexOfJoint(7)] = i * settings.gridStep;
      p[configIndexOfJoint(8)] = j * settings.gridStep;
      if (p[configIndexOfJoint(8)] <= puppet.joint(8).maxAngle && checker.isFree(p))
        ring.emplace_back(p[configIndexOfJoint(7)], p[configIndexOfJoint(8)]);
    }
  ASSERT_GE(ring.size(), 2u);
  // Whichever of them the previous frame sat on is the one picked: no jump.
  for (auto& target : {ring.front(), ring.back()}) {
    LegSearchResult r = searchFreeLegPose(checker, q, target.first, target.second, settings);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.depth, d);
    EXPECT_NEAR(r.thigh, target.first, 1e-12);
    EXPECT_NEAR(r.shin, target.second, 1e-12);
  }
}

TEST(LegSearch, GivesUpWithinItsBoundWhenTheHipIsBuried) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  LegCollisionChecker checker(floorAt(0.9), puppet, Leg{9, 10});
  Configuration q = restConfiguration(puppet, 1.2, 0.6);
  LegSearchSettings settings;
  settings.maxDepth = 10;
  LegSearchResult r = searchFreeLegPose(checker, q, 0.0, 0.0, settings);
  EXPECT_FALSE(r.found);
  EXPECT_LE(r.checks, 21L * 21L);
}

// A hip held too low over a floor for the leg to fold out of it (the terrain's step under a body
// held up: no free pose for a while), then rising until the leg comes free. The memory of the
// previous search changes no result, finds the first free pose at the same pose the exhaustive
// search does, and over the held stretch checks a small part of what the exhaustive search does.
TEST(LegSearch, TheLastSearchsMemoryChangesNoResultAndSparesTheHeldStretch) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  LegCollisionChecker checker(floorAt(kFloorTop), puppet, Leg{7, 8});
  LegSearchSettings settings;
  settings.gridStep = 2 * M_PI / 180;  // coarse: the whole joint range is a grid of some 3,800 poses
  settings.maxDepth = 70;
  LegSearchMemory memory;
  long heldChecks = 0, heldChecksWithMemory = 0, heldSearches = 0;
  bool freed = false;
  for (int step = 0; step < 40 && !freed; ++step) {
    // 1 cm/s sideways while held, 5 mm a step up after 25 steps; the body rocks a little and
    // the leg's own start moves by a fraction of a grid step.
    const double rise = step < 25 ? 0.0 : 0.005 * (step - 24);
    Configuration q = restConfiguration(puppet, 1.2 + 0.0001 * step, kFloorTop + 0.07 + rise);
    q[2] = 0.01 * std::sin(0.3 * step);
    q[configIndexOfJoint(7)] = 0.2 + 0.003 * step;
    q[configIndexOfJoint(8)] = -0.5 - 0.002 * step;
    const LegSearchResult plain = searchFreeLegPose(checker, q, 0.1, -0.4, settings);
    const LegSearchResult remembered = searchFreeLegPose(checker, q, 0.1, -0.4, settings, &memory);
    ASSERT_EQ(remembered.found, plain.found) << step;
    EXPECT_EQ(remembered.thigh, plain.thigh) << step;
    EXPECT_EQ(remembered.shin, plain.shin) << step;
    EXPECT_EQ(remembered.depth, plain.depth) << step;
    EXPECT_EQ(remembered.checks + remembered.proven, plain.checks) << step;  // the same poses visited
    if (step < 25) {
      ASSERT_FALSE(plain.found) << "the leg fits under the hip at step " << step;
      if (step > 0) heldChecks += plain.checks, heldChecksWithMemory += remembered.checks, ++heldSearches;
    }
    freed = plain.found;
  }
  EXPECT_TRUE(freed);  // it rose far enough for the leg to fit
  ASSERT_GT(heldSearches, 0);
  EXPECT_GT(heldChecks, heldSearches * 3000L);  // each exhaustive
  EXPECT_LT(heldChecksWithMemory * 20, heldChecks) << heldChecksWithMemory << " of " << heldChecks;
}

// A memory made against other obstacles (another facing's) is not used.
TEST(LegSearch, AMemoryOfOtherObstaclesIsNotUsed) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  LegCollisionChecker low(floorAt(kFloorTop), puppet, Leg{7, 8}), high(floorAt(kFloorTop + 0.2), puppet, Leg{7, 8});
  LegSearchSettings settings;
  settings.gridStep = 2 * M_PI / 180;
  settings.maxDepth = 70;
  const Configuration q = restConfiguration(puppet, 1.2, kFloorTop + 0.25);
  LegSearchMemory memory;
  EXPECT_FALSE(searchFreeLegPose(high, q, 0, 0, settings, &memory).found);  // buried to the knee
  const LegSearchResult r = searchFreeLegPose(low, q, 0, 0, settings, &memory);
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.proven, 0);
}

}  // namespace
}  // namespace sp
