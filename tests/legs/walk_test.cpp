// Walking (issue 13): the surface under the feet, the reach of a planted leg, the walking
// figures, and a walk over flat ground whose feet plant and step in alternation.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/kinematics.h"
#include "stages/legs/foot_contact.h"
#include "stages/legs/ground_stance.h"
#include "stages/legs/ground_surface.h"
#include "stages/legs/leg_motion.h"
#include "stages/legs/walk_metrics.h"
#include "legs_test_support.h"

namespace sp {
namespace {

using legs_testing::sampleTrajectory;
using legs_testing::shippedScene;
using legs_testing::smoothStep;

const NamedPolygons kFlatGround{{"ground", {{0.0, 0.0}, {4.0, 0.0}, {4.0, 0.25}, {0.0, 0.25}}}};

TEST(GroundSurface, FindsTheTopOfTheFirstObstacleBelow) {
  // A deck over an arch: above the deck its top; under the arch the ground below.
  const NamedPolygons scene{{"ground", {{0, 0}, {4, 0}, {4, 0.2}, {0, 0.2}}},
                            {"deck", {{1, 0.5}, {3, 0.5}, {3, 0.45}, {1, 0.45}}}};
  const GroundSurface surface(scene);
  EXPECT_NEAR(*surface.heightBelow(2.0, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(*surface.heightBelow(2.0, 0.4), 0.2, 1e-12);
  EXPECT_NEAR(*surface.heightBelow(0.5, 1.0), 0.2, 1e-12);
  EXPECT_FALSE(surface.heightBelow(5.0, 1.0).has_value());
  EXPECT_NEAR(surface.meanHeight(1.0, 0.5, 1.0, -1), (4 * 0.2 + 5 * 0.5) / 9, 1e-12);
}

TEST(FootContact, ReachPutsTheSoleOnTheTargetWithTheKneeForwards) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const Joint& shin = puppet.joint(8);
  const Sole sole = soleOfShin(shin);
  EXPECT_LT(sole.heel.x(), sole.toe.x());
  EXPECT_NEAR(sole.heel.y(), -0.17, 0.001);  // traced from the boot's image
  const Eigen::Vector2d hip{1.0, 0.6};
  for (double dx : {-0.1, 0.0, 0.08}) {
    const Eigen::Vector2d target{hip.x() + dx, 0.32};
    const LegReach r = reachPoint(hip, shin.pivot, sole.heel, target);
    ASSERT_TRUE(r.reached) << dx;
    EXPECT_LT((solePointWorld(hip, shin.pivot, sole.heel, r.thigh, r.shin) - target).norm(), 1e-9) << dx;
    EXPECT_LE(r.shin - r.thigh, 0.1 + 1e-9) << dx;  // the knee bends forwards (or is straight)
  }
  EXPECT_FALSE(reachPoint(hip, shin.pivot, sole.heel, {hip.x(), 0.0}).reached);
}

TEST(WalkMetrics, HangingFeetAreOffTheSurfaceAndRigidLegsDoNotStep) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto frames = sampleTrajectory(25, 4.0, [&](double t) { return restConfiguration(puppet, 0.5 + 0.25 * t, 0.6); });
  const WalkMetrics m = measureWalk(puppet, kFlatGround, frames);
  EXPECT_EQ(m.lowerFootOnSurface, 0.0);
  // Straight legs: the soles hang thigh + shin below the hip (0.32 m for the scholar).
  double soleBelowHip = -puppet.joint(8).pivot.y();
  for (const Eigen::Vector2d& p : puppet.joint(8).part.outline) soleBelowHip = std::max(soleBelowHip, -puppet.joint(8).pivot.y() - p.y());
  EXPECT_NEAR(soleBelowHip, 0.32, 0.002);
  EXPECT_NEAR(m.lowerFootClearanceP95, 0.6 - soleBelowHip - 0.25, 1e-9);
  EXPECT_EQ(m.nearThighRange, 0.0);
  EXPECT_EQ(m.legSecondDifferenceP99, 0.0);
  EXPECT_NEAR(m.pelvisStepRatioP99, 0.0, 1e-9);
  EXPECT_EQ(m.movingFrames, static_cast<long>(frames.size()));
}

TEST(GroundStance, LowersAHangingPelvisOntoTheSurfaceAndLeavesAHighOneAlone) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto low = sampleTrajectory(25, 2.0, [&](double t) { return restConfiguration(puppet, 0.5 + 0.25 * t, 0.62); });
  auto high = sampleTrajectory(25, 2.0, [&](double t) { return restConfiguration(puppet, 0.5 + 0.25 * t, 1.2); });
  const auto grounded = groundTrajectory(puppet, kFlatGround, low, {}, {}, nullptr);
  const auto kept = groundTrajectory(puppet, kFlatGround, high, {}, {}, nullptr);
  for (size_t i = 0; i < low.size(); ++i) {
    EXPECT_NEAR(grounded[i].q[1], 0.25 + walkingPelvisHeight(puppet), 1e-9);
    EXPECT_EQ(grounded[i].q[0], low[i].q[0]);
    EXPECT_EQ(kept[i].q, high[i].q);
  }
}

// The scholar walks 2 m in 8 s over flat ground (smooth start and stop), feet hanging 3 cm up.
std::vector<TimedConfiguration> flatWalk(const Puppet& puppet) {
  return sampleTrajectory(25, 8.0, [&](double t) { return restConfiguration(puppet, 0.5 + 2.0 * smoothStep(t / 8.0), 0.6); });
}

TEST(Walking, FeetPlantAndTheLegsStepInAlternation) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto motion = computeLegMotion(puppet, kFlatGround, flatWalk(puppet));
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, kFlatGround, motion->frames);
  SCOPED_TRACE(walkMetricsLine(m));
  // The targets this model meets (planted slip and the legs' second difference it does
  // not yet: see the report of issue 13).
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_LE(m.lowerFootClearanceP95, 0.01);
  EXPECT_LE(m.thighCorrelation, -0.3);
  EXPECT_GE(m.nearThighRange, 15 * M_PI / 180);
  EXPECT_GE(motion->stats.footfalls, 6);
  EXPECT_EQ(motion->stats.framesWithLegContact, 0);
}

TEST(Walking, KeyFrameLegAnglesAreHonouredAtTheirTimes) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  std::vector<KeyFrame> keys(2);
  keys[0].time = 0;
  keys[1].time = 8;
  for (KeyFrame& key : keys) {
    key.q[configIndexOfJoint(7)] = 40 * M_PI / 180;
    key.q[configIndexOfJoint(8)] = -80 * M_PI / 180;
  }
  auto motion = computeLegMotion(puppet, kFlatGround, flatWalk(puppet), {}, keys);
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  for (const TimedConfiguration* f : {&motion->frames.front(), &motion->frames.back()}) {
    EXPECT_NEAR(f->q[configIndexOfJoint(7)], 40 * M_PI / 180, 1e-9) << f->t;
    EXPECT_NEAR(f->q[configIndexOfJoint(8)], -80 * M_PI / 180, 1e-9) << f->t;
  }
  // Between, the legs walk (the near thigh moves well away from the key angle).
  double least = 1e9;
  for (const auto& f : motion->frames) least = std::min(least, f.q[configIndexOfJoint(7)]);
  EXPECT_LT(least, 20 * M_PI / 180);
}

}  // namespace
}  // namespace sp
