// Up a high riser (issue 13, legs-18): an 11 cm step, a third of the scholar's leg, as on the
// terrain. The pelvis rises as the front foot goes up, a foot is set down clear of the riser's
// edge (in front of its foot or well up on the tread), and a step over the edge lifts the whole
// foot over it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pipeline/kinematics.h"
#include "stages/legs/ground_stance.h"
#include "stages/legs/leg_motion.h"
#include "stages/legs/walk_metrics.h"
#include "legs_test_support.h"

namespace sp {
namespace {

using legs_testing::sampleTrajectory;
using legs_testing::shippedScene;
using legs_testing::smoothStep;

constexpr double kEdge = 1.0;    // m: the riser's x
constexpr double kLower = 0.20;  // m: the ground before it

// Ground at kLower rising by `rise` at kEdge.
NamedPolygons riser(double rise) {
  return {{"ground", {{0.0, 0.0}, {3.0, 0.0}, {3.0, kLower + rise}, {kEdge, kLower + rise}, {kEdge, kLower}, {0.0, kLower}}}};
}

// A straight planner line over the riser at the walk's pace (0.3 m/s).
std::vector<TimedConfiguration> walkOverRiser(const Puppet& puppet) {
  return sampleTrajectory(25, 6.0, [&](double t) { return restConfiguration(puppet, 0.3 + 1.5 * smoothStep(t / 6.0), 0.6); });
}

// The pelvis height at the first frame whose pelvis has passed x.
double heightAt(const std::vector<TimedConfiguration>& frames, double x) {
  for (const TimedConfiguration& f : frames)
    if (f.q[0] >= x) return f.q[1];
  return frames.back().q[1];
}

TEST(GroundStance, UpAHighRiserThePelvisRisesAsTheFrontFootGoesUp) {
  // Held down to the lower foot's reach, the pelvis used to rise only once the hip was past the
  // riser by the stride's half width: the foot on the tread folded to its stop. Now it rises by
  // the riser's height from 8 cm before the edge to 4 cm past it; a stair's 5 cm riser keeps
  // the grounding it had.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const auto frames = walkOverRiser(puppet);
  GroundStanceSettings off;
  off.riserRiseTo = off.riserRiseFrom;  // the pass left out (legs-17)
  const auto high = groundTrajectory(puppet, riser(0.11), frames, {}, {}, nullptr);
  const auto highOff = groundTrajectory(puppet, riser(0.11), frames, {}, off, nullptr);
  const double stance = stancePelvisHeight(puppet);
  const GroundStanceSettings settings;
  // Up to where the rise begins, as before; past its end, standing on the tread.
  // (There the riser's pass leaves the grounding as it was, or lower: left out, the skirt's hem
  // touched the riser under the low pelvis and those frames took less of the grounding.)
  EXPECT_LE(heightAt(high, kEdge + settings.riserRiseFrom - 0.02), heightAt(highOff, kEdge + settings.riserRiseFrom - 0.02) + 1e-9);
  EXPECT_GE(heightAt(high, kEdge + settings.riserRiseTo + 0.01), kLower + 0.11 + stance - 0.002);
  EXPECT_LT(heightAt(highOff, kEdge + settings.riserRiseTo + 0.01), kLower + 0.11 + stance - 0.04);
  // Half way it has risen about half the riser (smoothstep), never faster than the riser's
  // height over the rise's run.
  const double half = heightAt(high, kEdge + 0.5 * (settings.riserRiseFrom + settings.riserRiseTo));
  EXPECT_GT(half, kLower + stance + 0.03);
  EXPECT_LT(half, kLower + stance + 0.08);
  for (size_t i = 1; i < high.size(); ++i) {
    const double dx = std::fabs(high[i].q[0] - high[i - 1].q[0]);
    EXPECT_LE(high[i].q[1] - high[i - 1].q[1], 1.5 * 1.5 * 0.11 / (settings.riserRiseTo - settings.riserRiseFrom) * dx + 1e-3)
        << "frame " << i;
  }
  // A low riser (a stair): the same either way.
  const auto low = groundTrajectory(puppet, riser(0.05), frames, {}, {}, nullptr);
  const auto lowOff = groundTrajectory(puppet, riser(0.05), frames, {}, off, nullptr);
  for (size_t i = 0; i < low.size(); ++i) EXPECT_EQ(low[i].q, lowOff[i].q) << "frame " << i;
}

TEST(Walking, UpAHighRiserTheFeetStepOntoTheTreadClearOfItsEdge) {
  // legs-17 set the last foot on the lower ground with its toe against the riser, the stance
  // drove the boot into it and the leg was pushed out, the planted foot dragged back 10 cm in a
  // frame; the step up was then stopped against the riser's face and jumped onto the tread.
  // (The front foot's step up may still be stopped there for a few frames before it goes over:
  // under a hip held low for the rear foot's reach the leg folds to its stop short of the edge.)
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const NamedPolygons ground = riser(0.11);
  auto motion = computeLegMotion(puppet, ground, walkOverRiser(puppet));
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, ground, motion->frames, {}, motion->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m));
  EXPECT_EQ(motion->stats.framesWithLegContact, 0);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_LE(m.plantedSlipP95, 0.004);
  // The legs step in opposition on the level before and after the riser (the pelvis over 20 cm
  // from its edge). Across it the puppet hops (legs-21: UpAHighRiserThePuppetHops below) and
  // both thighs rise together, so over the whole of this short walk the correlation is only
  // -0.08 (legs-20, which walked the foot into the riser's face: -0.73); the shipped terrain's
  // whole walk is asserted in legs_stage_test.
  std::vector<double> nearThigh, farThigh;
  for (const TimedConfiguration& f : motion->frames) {
    if (std::fabs(f.q[0] - kEdge) < 0.2) continue;
    nearThigh.push_back(f.q[static_cast<size_t>(configIndexOfJoint(7))]);
    farThigh.push_back(f.q[static_cast<size_t>(configIndexOfJoint(9))]);
  }
  EXPECT_LE(legs_testing::correlation(nearThigh, farThigh), -0.3);
  const Kinematics kinematics(puppet);
  const int shins[2] = {8, 10};
  bool upBoth = true;
  for (size_t i = 0; i < motion->frames.size(); ++i) {
    const std::vector<Polygon> outlines = kinematics.worldOutlines(motion->frames[i].q);
    for (int l = 0; l < 2; ++l) {
      const Polygon& shin = outlines[static_cast<size_t>(shins[l] - 1)];
      double lowest = shin[0].y();
      for (const Eigen::Vector2d& p : shin) lowest = std::min(lowest, p.y());
      const bool planted = (motion->stats.plantedFeet[i] >> l & 1) != 0;
      // A planted foot stands on one side of the edge, clear of it: no foot point within 1 cm of
      // the edge near the surface (its toe against the riser's foot, its heel over the edge).
      if (planted) {
        for (const Eigen::Vector2d& p : shin) {
          if (p.y() >= lowest + 0.02) continue;
          EXPECT_GT(std::fabs(p.x() - kEdge), 0.01) << "frame " << i << " leg " << l;
        }
      }
      if (i + 1 == motion->frames.size()) upBoth = upBoth && lowest > kLower + 0.1;
    }
  }
  EXPECT_TRUE(upBoth);
  // legs-17 on this walk: 0.340 rad/frame^2 (99th percentile); legs-18: 0.077; legs-21: 0.059.
  EXPECT_LE(m.legSecondDifferenceP99, 0.07);
}

// The frame at which a foot of `frames` first has a point past the riser's edge while its
// lowest point is over the tread's height (its sole passing over the edge); -1 if none does.
long firstFrameOverTheEdge(const Puppet& puppet, const std::vector<TimedConfiguration>& frames, double rise) {
  const Kinematics kinematics(puppet);
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::vector<Polygon> outlines = kinematics.worldOutlines(frames[i].q);
    for (int shin : {8, 10}) {
      const Polygon& foot = outlines[static_cast<size_t>(shin - 1)];
      double lowest = foot[0].y(), front = foot[0].x();
      for (const Eigen::Vector2d& p : foot) lowest = std::min(lowest, p.y()), front = std::max(front, p.x());
      if (front > kEdge && lowest > kLower + rise) return static_cast<long>(i);
    }
  }
  return -1;
}

TEST(Walking, UpAHighRiserThePuppetHopsItsBodyRisingAsTheFrontFootGoesOver) {
  // From a hip the lower foot still reaches, the scholar's leg cannot carry its foot over an
  // 11 cm edge inside its joint limits (the thigh would pass 70 deg): legs-20 held the foot
  // against the riser's face and it jumped onto the tread at the landing. Now the body rises as
  // the foot goes over: at the first frame a foot is over the edge the pelvis is higher than
  // the stance alone puts it, and no leg is at its thigh limit or its knee stop on the way up.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const NamedPolygons ground = riser(0.11);
  const auto frames = walkOverRiser(puppet);
  LegMotionSettings walked;
  walked.riserHop = false;
  auto hop = computeLegMotion(puppet, ground, frames);
  auto walk = computeLegMotion(puppet, ground, frames, walked);
  ASSERT_TRUE(hop.isOk() && walk.isOk());
  const WalkMetrics m = measureWalk(puppet, ground, hop->frames, {}, hop->stats.plantedFeet);
  const WalkMetrics before = measureWalk(puppet, ground, walk->frames, {}, walk->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m) + " | without the hop: " + walkMetricsLine(before));
  EXPECT_EQ(hop->stats.framesWithLegContact, 0);
  const long over = firstFrameOverTheEdge(puppet, hop->frames, 0.11);
  ASSERT_GE(over, 0);
  const auto grounded = groundTrajectory(puppet, ground, frames, {}, {}, nullptr);
  EXPECT_GT(hop->frames[static_cast<size_t>(over)].q[1], grounded[static_cast<size_t>(over)].q[1] + 0.02);
  // From a second before the foot goes over until both feet are up: no thigh at its limit, no
  // knee at its stop (within 1 deg).
  long atLimit = 0, atLimitWalked = 0;
  auto limits = [&](const Configuration& q) {
    for (int thigh : {7, 9})
      if (q[static_cast<size_t>(configIndexOfJoint(thigh))] > puppet.joint(thigh).maxAngle - M_PI / 180) return true;
    for (int knee : {8, 10})
      if (q[static_cast<size_t>(configIndexOfJoint(knee))] < puppet.joint(knee).minAngle + M_PI / 180) return true;
    return false;
  };
  for (size_t i = static_cast<size_t>(std::max(0L, over - 25)); i < hop->frames.size(); ++i) {
    if (hop->frames[i].q[0] > kEdge + 0.15) break;
    atLimit += limits(hop->frames[i].q);
    atLimitWalked += limits(walk->frames[i].q);
  }
  EXPECT_EQ(atLimit, 0);
  EXPECT_GT(atLimitWalked, 0);  // (legs-20: 2 frames; the pelvis at the first frame over the edge 5 cm above the stance)
  // The pelvis stays smooth through the hop, and the legs smoother than walking into the riser.
  EXPECT_LE(m.pelvisStepRatioP99, 0.5);
  EXPECT_LT(m.legSecondDifferenceP99, before.legSecondDifferenceP99);
}

}  // namespace
}  // namespace sp
