// The legs rebuilt along a trajectory: they swing and settle, the output does not depend on the
// frame rate, the same input gives the same bytes, and legs comply with the ground.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/motion_file.h"
#include "legs_test_support.h"
#include "pipeline/kinematics.h"
#include "stages/legs/leg_motion.h"

namespace sp {
namespace {

using legs_testing::sampleTrajectory;
using legs_testing::shippedScene;
using legs_testing::smoothStep;

// The scholar walks 1.6 m in 3 s (smooth start and stop), bobbing and rocking, then stands.
Configuration walkAndStop(const Puppet& puppet, double t, double baseY) {
  Configuration q = restConfiguration(puppet, 0.5 + 1.6 * smoothStep(t / 3.0), baseY);
  const double moving = t < 3.0 ? std::sin(M_PI * t / 3.0) : 0.0;
  q[1] += 0.01 * std::sin(2 * M_PI * t * 1.5) * moving;
  q[2] = 0.05 * std::sin(2 * M_PI * t * 0.75) * moving;
  q[configIndexOfJoint(3)] = 0.4 * std::sin(2 * M_PI * t * 0.75) * moving;
  return q;
}

double worldAngleOf(const Configuration& q, int jointId) {
  double angle = q[2];
  if (jointId == 8 || jointId == 10) angle += q[configIndexOfJoint(jointId - 1)];
  return angle + q[configIndexOfJoint(jointId)];
}

TEST(TimedPath, PassesThroughTheFramesAndReproducesCubicMotion) {
  auto cubic = [](double t) { return 0.3 + 0.2 * t - 0.5 * t * t + 0.25 * t * t * t; };
  std::vector<TimedConfiguration> frames;
  for (int i = 0; i <= 12; ++i) {
    TimedConfiguration f{i * 0.04, {}};
    for (int d = 0; d < kDof; ++d) f.q[d] = cubic(f.t) * (d + 1);
    frames.push_back(f);
  }
  TimedPathSampler sampler(frames);
  for (double t = 0; t <= 0.48; t += 0.0037)
    for (int d = 0; d < kDof; ++d) EXPECT_NEAR(sampler.at(t)[d], cubic(t) * (d + 1), 1e-12) << t;
  // Outside it goes on at the end velocity.
  const double slope = 0.2 - 1.0 * 0.48 + 0.75 * 0.48 * 0.48;
  EXPECT_NEAR(sampler.at(0.5)[0], cubic(0.48) + 0.02 * slope, 1e-12);
}

// Ctrl-C: a stop that answers true ends the computation as interrupted, soon (within the
// simulation, not after it); one that never does changes nothing.
TEST(LegMotion, AStopRequestEndsTheComputationAsInterrupted) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto frames = sampleTrajectory(25, 9.0, [&](double t) { return walkAndStop(puppet, t, 1.0); });
  LegMotionSettings settings;
  int asked = 0;
  settings.stop = [&] { return ++asked >= 3; };
  auto stopped = computeLegMotion(puppet, {}, frames, settings);
  ASSERT_FALSE(stopped.isOk());
  EXPECT_EQ(stopped.status().code(), StatusCode::kInterrupted) << stopped.status().message();
  EXPECT_EQ(asked, 3);  // it stopped at the first answer of true
  settings.stop = [] { return false; };
  auto whole = computeLegMotion(puppet, {}, frames, settings), plain = computeLegMotion(puppet, {}, frames);
  ASSERT_TRUE(whole.isOk() && plain.isOk());
  ASSERT_EQ(whole->frames.size(), plain->frames.size());
  for (size_t i = 0; i < whole->frames.size(); ++i) EXPECT_EQ(whole->frames[i].q, plain->frames[i].q) << i;
}

TEST(LegMotion, LegsSwingWhileTheBodyMovesAndSettleWhenItStops) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto frames = sampleTrajectory(25, 9.0, [&](double t) { return walkAndStop(puppet, t, 1.0); });
  auto motion = computeLegMotion(puppet, {}, frames);
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  ASSERT_EQ(motion->frames.size(), frames.size());
  for (int j : {7, 8, 9, 10}) {
    double swing = 0, rest = 0;
    for (auto& f : motion->frames) {
      const double angle = std::fabs(worldAngleOf(f.q, j));
      if (f.t < 3.5) swing = std::max(swing, angle);
      if (f.t > 8.0) rest = std::max(rest, angle);
    }
    EXPECT_GT(swing, 2.0 * M_PI / 180) << j;  // visibly swinging while it walks
    EXPECT_LT(rest, 0.05 * swing) << j;       // and hanging still 5 s after it stopped
  }
  // The planner's leg values are replaced, the rest is the input.
  for (size_t i = 0; i < frames.size(); ++i)
    for (int d = 0; d < 8; ++d) EXPECT_EQ(motion->frames[i].q[d], frames[i].q[d]);
  EXPECT_EQ(motion->stats.framesCorrected, 0);
  EXPECT_EQ(motion->stats.searches, 0);
}

// Largest leg-angle difference at the times the two motions share.
double sharedTimeDifference(const LegMotion& a, const LegMotion& b) {
  double worst = 0;
  size_t shared = 0;
  for (auto& fa : a.frames)
    for (auto& fb : b.frames)
      if (std::fabs(fa.t - fb.t) < 1e-9) {
        ++shared;
        for (int j = 7; j <= 10; ++j)
          worst = std::max(worst, std::fabs(fa.q[configIndexOfJoint(j)] - fb.q[configIndexOfJoint(j)]));
      }
  EXPECT_GE(shared, a.frames.size() - 1);
  return worst;
}

TEST(LegMotion, TwentyFiveAndFiftyFpsAgreeAtSharedTimes) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto walk = [&](double t) { return walkAndStop(puppet, t, 1.0); };
  auto at25 = computeLegMotion(puppet, {}, sampleTrajectory(25, 5.0, walk));
  auto at50 = computeLegMotion(puppet, {}, sampleTrajectory(50, 5.0, walk));
  ASSERT_TRUE(at25.isOk() && at50.isOk());
  EXPECT_LT(sharedTimeDifference(*at25, *at50), 0.1 * M_PI / 180);
}

TEST(LegMotion, TwentyFiveAndFiftyFpsAgreeWhileTheFeetTouchTheGround) {
  const Scene scene = shippedScene("terrain");
  const Puppet& puppet = scene.actors[0].puppet;
  const NamedPolygons ground = sameLayerObstacles(scene, "stage");
  auto walk = [&](double t) { return walkAndStop(puppet, t, 0.54); };
  LegMotionSettings pendulumsOnly;  // the paper's legs: free pendulums bent out of the ground
  pendulumsOnly.footContact = false;
  pendulumsOnly.softZone = 0;  // hard stops, as in the paper (soft limits are checked without contact above)
  auto at25 = computeLegMotion(puppet, ground, sampleTrajectory(25, 5.0, walk), pendulumsOnly);
  auto at50 = computeLegMotion(puppet, ground, sampleTrajectory(50, 5.0, walk), pendulumsOnly);
  ASSERT_TRUE(at25.isOk() && at50.isOk());
  EXPECT_GT(at25->stats.framesCorrected, 0);  // the feet do meet the ground
  EXPECT_EQ(at25->stats.framesWithLegContact, 0);
  EXPECT_EQ(at50->stats.framesWithLegContact, 0);
  // Contact makes discrete grid choices, and the two frame rates give slightly different pelvis
  // splines, so a choice can differ by a grid step or two; it then fades out.
  EXPECT_LT(sharedTimeDifference(*at25, *at50), 3 * LegSearchSettings{}.gridStep);
}

TEST(LegMotion, SameInputGivesTheSameBytes) {
  const Scene scene = shippedScene("terrain");
  const Actor& actor = scene.actors[0];
  auto frames = sampleTrajectory(25, 5.0, [&](double t) { return walkAndStop(actor.puppet, t, 0.54); });
  auto a = computeLegMotion(actor.puppet, sameLayerObstacles(scene, actor.layer), frames);
  auto b = computeLegMotion(actor.puppet, sameLayerObstacles(scene, actor.layer), frames);
  ASSERT_TRUE(a.isOk() && b.isOk());
  const std::string bytes = motionFileJson(
      25, {motionActorJson(scene, actor, a->frames, legMotionStatsJson(a->stats), walkMetricsJson(a->walk))});
  EXPECT_EQ(bytes, motionFileJson(25, {motionActorJson(scene, actor, b->frames, legMotionStatsJson(b->stats),
                                                       walkMetricsJson(b->walk))}));
  auto back = motionFileFromJson(bytes);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  ASSERT_EQ(back->actors.size(), 1u);
  ASSERT_EQ(back->actors[0].frames.size(), frames.size());
  EXPECT_EQ(back->actors[0].frames[40].q, a->frames[40].q);
  EXPECT_EQ(back->actors[0].actor, "scholar");
}

// Issue 13: a leg held in an obstacle (no free pose anywhere: the hip 7 cm over a floor) is not
// searched exhaustively again at every 10 ms tick and frame: a stretch twice as long costs less
// than one exhaustive search more (at every tick it cost one per leg).
TEST(LegMotion, AHeldStretchTwiceAsLongCostsLessThanOneSearchMore) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const NamedPolygons floor{{"floor", Polygon{{0, 0}, {3.2, 0}, {3.2, 0.3}, {0, 0.3}}}};
  LegMotionSettings settings;
  settings.footContact = false;  // the pelvis stays where the trajectory holds it
  settings.search.gridStep = 2 * M_PI / 180;  // coarse: the joint range is a grid of some 3,800 poses
  settings.search.maxDepth = 70;
  auto heldPose = [&](double t) { return restConfiguration(puppet, 1.2 + 0.01 * t, 0.37); };
  auto held = [&](double seconds) {
    auto motion = computeLegMotion(puppet, floor, sampleTrajectory(25, seconds, heldPose), settings);
    EXPECT_TRUE(motion.isOk()) << motion.status().message();
    return motion.isOk() ? motion->stats : LegMotionStats{};
  };
  const LegMotionStats one = held(0.6), two = held(1.2);
  const long exhaustive = searchFreeLegPose(LegCollisionChecker(floor, puppet, Leg{7, 8}), heldPose(0), 0, 0,
                                            settings.search).checks;
  EXPECT_GT(exhaustive, 3000);
  EXPECT_EQ(two.searchesFound, 0);
  EXPECT_EQ(two.framesWithoutFreePose.size(), 31u);
  EXPECT_GE(two.searches - one.searches, 2 * (60 + 15));  // both legs at every tick and frame
  EXPECT_LT(two.collisionChecks - one.collisionChecks, exhaustive)
      << one.collisionChecks << " checks over 0.6 s, " << two.collisionChecks << " over 1.2 s";
  EXPECT_GT(two.posesProven, two.collisionChecks);
}

TEST(LegMotion, RejectsFramesOutOfOrder) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  std::vector<TimedConfiguration> frames{{0.0, restConfiguration(puppet, 1, 1)}, {0.0, restConfiguration(puppet, 1, 1)}};
  auto motion = computeLegMotion(puppet, {}, frames);
  EXPECT_FALSE(motion.isOk());
  EXPECT_EQ(motion.status().code(), StatusCode::kBadInput);
  EXPECT_FALSE(computeLegMotion(puppet, {}, {}).isOk());
}

}  // namespace
}  // namespace sp
