// Walking (issue 13): the surface under the feet, the reach of a planted leg, the walking
// figures, and a walk over flat ground whose feet plant and step in alternation.
#include <gtest/gtest.h>

#include <algorithm>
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

TEST(GroundSurface, ChordDeviationTellsAStraightSlopeFromARiser) {
  const NamedPolygons slope{{"slope", {{0, 0}, {4, 0}, {4, 1.0}, {0, 0.2}}}};  // 1 in 5 all the way
  const NamedPolygons step{{"step", {{0, 0}, {4, 0}, {4, 0.3}, {2, 0.3}, {2, 0.2}, {0, 0.2}}}};  // a 10 cm riser at 2
  const GroundSurface onSlope(slope), onStep(step);
  EXPECT_NEAR(onSlope.chordDeviation(2.0, 0.12, 2.0), 0.0, 1e-12);
  EXPECT_NEAR(onSlope.meanHeight(2.0, 0.12, 2.0, 0) - onSlope.lowestHeight(2.0, 0.12, 2.0, 0), 0.024, 1e-12);
  // Across the riser the samples sit off the chord by half the riser (the middle one, on top).
  EXPECT_NEAR(onStep.chordDeviation(2.0, 0.12, 2.0), 0.05, 1e-12);
  EXPECT_NEAR(onStep.chordDeviation(1.5, 0.12, 2.0), 0.0, 1e-12);  // level ground before it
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
    EXPECT_NEAR(grounded[i].q[1], 0.25 + stancePelvisHeight(puppet), 1e-9);
    EXPECT_EQ(grounded[i].q[0], low[i].q[0]);
    EXPECT_EQ(kept[i].q, high[i].q);
  }
}

TEST(GroundStance, AFreeStanceKeepsThePlannersHeightUntilTheNextKeyFrame) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto low = sampleTrajectory(25, 3.0, [&](double t) { return restConfiguration(puppet, 0.5 + 0.25 * t, 0.62); });
  std::vector<KeyFrame> keys(3);
  for (int k = 0; k < 3; ++k) keys[static_cast<size_t>(k)].time = k;
  keys[1].stance = "free";
  GroundStanceStats stats;
  const auto out = groundTrajectory(puppet, kFlatGround, low, keys, {}, &stats);
  const double grounded = 0.25 + stancePelvisHeight(puppet);
  for (size_t i = 0; i < low.size(); ++i) {
    const double t = low[i].t;
    if (t >= 1 - 1e-9 && t < 2 - 1e-9) {
      EXPECT_EQ(out[i].q[1], 0.62) << t;  // free: as written
    }
    if (t < 0.5 || t > 2.5) {
      EXPECT_NEAR(out[i].q[1], grounded, 1e-9) << t;
    }
  }
  EXPECT_EQ(stats.framesGrounded, static_cast<long>(low.size()) - 25);  // the 25 free frames only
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
  // The issue's targets this model meets (planted slip and the legs' second difference it does
  // not yet: see the report of issue 13).
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_LE(m.lowerFootClearanceP95, 0.01);
  EXPECT_LE(m.thighCorrelation, -0.3);
  EXPECT_GE(m.nearThighRange, 15 * M_PI / 180);
  EXPECT_GE(motion->stats.footfalls, 6);
  EXPECT_EQ(motion->stats.framesWithLegContact, 0);
}

TEST(Walking, AToeDownSoleRollsAboutTheCornerItRestsOnAndDoesNotSlide) {
  // The scholar's sole is tilted toe down whenever his knee is bent (there is no ankle): only
  // the toe touches. Friction holds that corner, so the sole rolls about it as the shin turns
  // over the stance; holding the sole's middle instead slid the toe back up to ~4 mm a frame
  // (p95 2.0 mm over this walk on legs-8).
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto motion = computeLegMotion(puppet, kFlatGround, flatWalk(puppet));
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, kFlatGround, motion->frames, {}, motion->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m));
  EXPECT_LE(m.plantedSlipP95, 0.0005);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_LE(m.thighCorrelation, -0.3);
}

TEST(Walking, OnASlopeAPlantedFootRestsOnTheSurfaceItselfAndHolds) {
  // Up and down a ramp (a slope of 1 in 5): a foot held over a level plane at its anchor
  // dipped its toe into the rising surface ahead, and the collision correction then moved the
  // planted leg. Every point of the foot now rests on the surface under it.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const NamedPolygons ramp{{"ramp", {{0.0, 0.0}, {4.0, 0.0}, {4.0, 0.25}, {2.6, 0.25}, {2.0, 0.37}, {1.4, 0.37}, {0.8, 0.25}, {0.0, 0.25}}}};
  const auto walk = sampleTrajectory(25, 8.0, [&](double t) {
    const double x = 0.4 + 2.6 * smoothStep(t / 8.0);
    const double rise = std::clamp(std::min(x - 0.8, 2.6 - x) / 0.6, 0.0, 1.0) * 0.12;  // the ramp's height over the ground
    return restConfiguration(puppet, x, 0.6 + rise);
  });
  auto motion = computeLegMotion(puppet, ramp, walk);
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, ramp, motion->frames, {}, motion->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m));
  EXPECT_LE(m.plantedSlipP95, 0.004);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_EQ(motion->stats.framesWithLegContact, 0);
  EXPECT_EQ(motion->stats.framesCorrected, 0);  // no leg pose needed bending out of the ramp (main: 59 frames)
}

TEST(Walking, FeetStepToALaterKeyFramesLegPoseInsteadOfBeingDraggedThere) {
  // A key frame at the end of a walk names the leg angles: the feet step to where that pose
  // puts them before it comes, and stand still there, rather than being dragged over the
  // blend by the key's angles.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  std::vector<KeyFrame> keys(1);
  keys[0].time = 8;
  for (int joint : {7, 9}) keys[0].q[configIndexOfJoint(joint)] = 40 * M_PI / 180;
  for (int joint : {8, 10}) keys[0].q[configIndexOfJoint(joint)] = -80 * M_PI / 180;
  auto motion = computeLegMotion(puppet, kFlatGround, flatWalk(puppet), {}, keys);
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  for (int joint = 7; joint <= 10; ++joint)
    EXPECT_NEAR(motion->frames.back().q[configIndexOfJoint(joint)], *keys[0].q[configIndexOfJoint(joint)], 1e-9);
  // Over the key's blend (the last 0.4 s) a planted foot does not move.
  const size_t from = motion->frames.size() - 11;
  const std::vector<TimedConfiguration> tail(motion->frames.begin() + static_cast<long>(from), motion->frames.end());
  const std::vector<int> planted(motion->stats.plantedFeet.begin() + static_cast<long>(from), motion->stats.plantedFeet.end());
  const WalkMetrics m = measureWalk(puppet, kFlatGround, tail, {}, planted);
  SCOPED_TRACE(walkMetricsLine(m));
  EXPECT_EQ(planted.back(), 3);  // both feet stand at the key frame
  EXPECT_LE(m.plantedSlipP95, 0.0005);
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

TEST(WalkMetrics, ASkimmingSwingFootIsNotTakenForAPlantedOne) {
  // A foot that slides along 5 mm above the ground at 2 cm a frame, the other hanging high.
  // By the surface alone it is on it (within 1 cm) and slides; told that the contact model
  // holds no foot planted, the planted slip has nothing to measure; told it holds it, it is
  // the 2 cm.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto frames = sampleTrajectory(25, 2.0, [&](double t) {
    Configuration q = restConfiguration(puppet, 0.5 + 0.5 * t, 0.25 + walkingPelvisHeight(puppet) + 0.005);
    q[configIndexOfJoint(9)] = 60 * M_PI / 180;  // the far leg lifted well clear
    return q;
  });
  const WalkMetrics bySurface = measureWalk(puppet, kFlatGround, frames);
  EXPECT_NEAR(bySurface.nearSurfaceSlipP95, 0.02, 1e-3);
  EXPECT_NEAR(bySurface.plantedSlipP95, 0.02, 1e-3);  // three frames in a row on the surface: planted
  const WalkMetrics lifted = measureWalk(puppet, kFlatGround, frames, {}, std::vector<int>(frames.size(), 0));
  EXPECT_EQ(lifted.plantedSlipP95, 0.0);
  EXPECT_NEAR(lifted.nearSurfaceSlipP95, 0.02, 1e-3);
  const WalkMetrics held = measureWalk(puppet, kFlatGround, frames, {}, std::vector<int>(frames.size(), 1));
  EXPECT_NEAR(held.plantedSlipP95, 0.02, 1e-3);
  // A single frame skimming between two lifted ones is no planted pair by the surface either.
  auto skim = frames;
  for (size_t i = 0; i < skim.size(); ++i)
    if (i % 3 != 0) skim[i].q[1] += 0.05;
  EXPECT_EQ(measureWalk(puppet, kFlatGround, skim).plantedSlipP95, 0.0);
}

// The legs of `faired` and `unfaired` agree wherever a foot is planted: the fairing moves lifted
// legs only, and the contact model (which feet hold, and where) is the same. The planted frame at
// each end of a swing lets go and takes hold softly (legs-16): there the point of the foot that
// rests on the surface keeps its x (no slide) and the foot may only rise off it.
void expectPlantedLegsUnchanged(const LegMotion& faired, const LegMotion& unfaired, const Puppet& puppet,
                                const std::vector<int>& facings = {}) {
  ASSERT_EQ(faired.stats.plantedFeet, unfaired.stats.plantedFeet);
  const auto legs = legsOfPuppet(puppet);
  ASSERT_TRUE(legs.isOk());
  const Kinematics kinematics(puppet);
  const std::vector<int>& planted = faired.stats.plantedFeet;
  for (size_t i = 0; i < faired.frames.size(); ++i)
    for (size_t l = 0; l < legs->size(); ++l) {
      if ((planted[i] & (1 << l)) == 0) continue;
      const bool swingEnd = (i > 0 && (planted[i - 1] & (1 << l)) == 0) ||
                            (i + 1 < planted.size() && (planted[i + 1] & (1 << l)) == 0);
      if (swingEnd) {
        const int facing = i < facings.size() ? facings[i] : 1;
        const size_t part = static_cast<size_t>((*legs)[l].shin - 1);
        const Polygon held = kinematics.worldOutlines(unfaired.frames[i].q, facing)[part];
        const Polygon soft = kinematics.worldOutlines(faired.frames[i].q, facing)[part];
        size_t v = 0;
        for (size_t j = 1; j < held.size(); ++j)
          if (held[j].y() < held[v].y()) v = j;
        EXPECT_NEAR(soft[v].x(), held[v].x(), 1e-4) << "frame " << i << " leg " << l;
        EXPECT_GE(soft[v].y(), held[v].y() - 1e-4) << "frame " << i << " leg " << l;
        continue;
      }
      for (int joint : {(*legs)[l].thigh, (*legs)[l].shin})
        EXPECT_EQ(faired.frames[i].q[configIndexOfJoint(joint)], unfaired.frames[i].q[configIndexOfJoint(joint)])
            << "frame " << i << " joint " << joint;
    }
}

TEST(Walking, TheContactModelsPlantedFeetAreRecordedAndALiftedLegIsSmoothed) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const auto trajectory = flatWalk(puppet);
  LegMotionSettings rough;
  rough.swingSmoothing = 0;
  rough.fairing.pull = 0;
  auto smoothed = computeLegMotion(puppet, kFlatGround, trajectory);
  auto raw = computeLegMotion(puppet, kFlatGround, trajectory, rough);
  ASSERT_TRUE(smoothed.isOk() && raw.isOk());
  ASSERT_EQ(smoothed->stats.plantedFeet.size(), trajectory.size());
  EXPECT_EQ(smoothed->stats.plantedFeet, raw->stats.plantedFeet);  // smoothing follows the contact, never changes it
  long both = 0, none = 0;
  for (int p : smoothed->stats.plantedFeet) both += p == 3, none += p == 0;
  EXPECT_GT(both, 0);  // standing at the start and the end
  EXPECT_GT(smoothed->stats.framesSmoothed, 0);
  EXPECT_EQ(raw->stats.framesSmoothed, 0);
  // A planted leg is exactly as the contact holds it (at a swing's ends its foot keeps its
  // hold); only lifted legs change, and they stay free.
  expectPlantedLegsUnchanged(*smoothed, *raw, puppet);
  EXPECT_EQ(smoothed->stats.framesWithLegContact, 0);
  const WalkMetrics a = measureWalk(puppet, kFlatGround, smoothed->frames, {}, smoothed->stats.plantedFeet);
  const WalkMetrics b = measureWalk(puppet, kFlatGround, raw->frames, {}, raw->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(a) + " | unsmoothed: " + walkMetricsLine(b));
  EXPECT_LT(a.legSecondDifferenceP99, b.legSecondDifferenceP99);
}

// There and back (issue 13, facing): 1.2 m to the right in 4 s, a second's stand, 1 m back to
// the left in 4 s; the puppet faces left from t = 5 s.
struct ThereAndBack {
  std::vector<TimedConfiguration> frames;
  std::vector<int> facings;
};
ThereAndBack thereAndBack(const Puppet& puppet) {
  ThereAndBack walk;
  walk.frames = sampleTrajectory(25, 9.0, [&](double t) {
    const double x = t < 5 ? 0.5 + 1.2 * smoothStep(t / 4.0) : 1.7 - 1.0 * smoothStep((t - 5) / 4.0);
    return restConfiguration(puppet, x, 0.6);
  });
  for (const TimedConfiguration& f : walk.frames) walk.facings.push_back(f.t < 5 - 1e-9 ? 1 : -1);
  return walk;
}

TEST(Walking, TheWalkBackLeftIsTheMirrorOfAWalkOnToTheRight) {
  // The legs are made in the puppet's own frame: walking back facing left must give exactly the
  // legs of walking on to the right over the mirrored ground (flat here, so the same ground),
  // and the flip must not disturb them.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const ThereAndBack there = thereAndBack(puppet);
  const size_t turn = 125;  // t = 5 s
  ASSERT_EQ(there.facings[turn - 1], 1);
  ASSERT_EQ(there.facings[turn], -1);
  std::vector<TimedConfiguration> onwards = there.frames;
  const double axis = there.frames[turn].q[0];
  for (size_t i = turn; i < onwards.size(); ++i) onwards[i].q[0] = 2 * axis - there.frames[i].q[0];
  auto turned = computeLegMotion(puppet, kFlatGround, there.frames, {}, {}, there.facings);
  auto straight = computeLegMotion(puppet, kFlatGround, onwards);
  ASSERT_TRUE(turned.isOk()) << turned.status().message();
  ASSERT_TRUE(straight.isOk()) << straight.status().message();
  ASSERT_EQ(turned->frames.size(), there.frames.size());
  double worst = 0;
  for (size_t i = 0; i < there.frames.size(); ++i) {
    EXPECT_EQ(turned->frames[i].q[0], there.frames[i].q[0]) << i;  // x stays the scene's, as planned
    for (int d = 1; d < kDof; ++d) worst = std::max(worst, std::fabs(turned->frames[i].q[d] - straight->frames[i].q[d]));
  }
  EXPECT_LT(worst, 1e-6);
  // Across the flip the legs run on (the puppet's own angles do not jump).
  for (int joint = 7; joint <= 10; ++joint) {
    const int d = configIndexOfJoint(joint);
    EXPECT_LT(std::fabs(turned->frames[turn].q[d] - turned->frames[turn - 1].q[d]), 1 * M_PI / 180) << joint;
  }
}

TEST(Walking, ThereAndBackKeepsTheFeetOnTheGroundAndStepsBothWays) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const ThereAndBack walk = thereAndBack(puppet);
  auto motion = computeLegMotion(puppet, kFlatGround, walk.frames, {}, {}, walk.facings);
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics all = measureWalk(puppet, kFlatGround, motion->frames, walk.facings);
  SCOPED_TRACE(walkMetricsLine(all));
  EXPECT_GE(all.lowerFootOnSurface, 0.9);
  EXPECT_LE(all.lowerFootClearanceP95, 0.01);
  EXPECT_EQ(motion->stats.framesWithLegContact, 0);
  // The walk back steps in opposition too, and a planted foot walking left moves left with
  // nothing: the mirrored world outlines of the way back hold still while planted.
  const std::vector<TimedConfiguration> back(motion->frames.begin() + 125, motion->frames.end());
  const WalkMetrics m = measureWalk(puppet, kFlatGround, back, std::vector<int>(back.size(), -1));
  SCOPED_TRACE(walkMetricsLine(m));
  EXPECT_LE(m.thighCorrelation, -0.3);
  EXPECT_GE(m.nearThighRange, 15 * M_PI / 180);
  // Facing left, the puppet's toes point to -x: the mirrored sole's toe lies left of its heel.
  const Kinematics kinematics(puppet);
  const Configuration& q = motion->frames[200].q;
  const Polygon rightFoot = kinematics.worldOutlines(q)[7], leftFoot = kinematics.worldOutlines(q, -1)[7];
  double rightMean = 0, leftMean = 0;
  for (auto& p : rightFoot) rightMean += p.x() - q[0];
  for (auto& p : leftFoot) leftMean += p.x() - q[0];
  EXPECT_NEAR(leftMean, -rightMean, 1e-9);
}

}  // namespace
}  // namespace sp

namespace sp {
namespace {

// Issue 13, second round: the causes of slips and kinks, one test each.

TEST(FootContact, TheKneeStaysOnOneBranchThroughFullStretch) {
  // The sole's middle straight below the hip, from a bent leg to out of reach: the knee angle
  // changes smoothly (the old choice of the straighter branch flipped the knee across the leg
  // where the other branch met the +5 deg stop: a jump of some 30 deg for 0.2 mm of travel).
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const Joint& shin = puppet.joint(8);
  const Sole sole = soleOfShin(shin);
  const Eigen::Vector2d middle = 0.5 * (sole.heel + sole.toe), hip{1.0, 0.6};
  const double full = shin.pivot.norm() + middle.norm();
  double previous = std::nan(""), worst = 0;
  for (double d = full - 0.02; d < full + 0.002; d += 0.0001) {
    const Eigen::Vector2d target{hip.x(), hip.y() - d};
    const LegReach r = reachPoint(hip, shin.pivot, middle, target);
    if (r.reached) {
      EXPECT_LT((solePointWorld(hip, shin.pivot, middle, r.thigh, r.shin) - target).norm(), 1e-9) << d;
    }
    const double knee = r.shin - r.thigh;
    if (!std::isnan(previous)) worst = std::max(worst, std::fabs(knee - previous));
    previous = knee;
  }
  EXPECT_LT(worst, 6 * M_PI / 180);  // near full stretch the angle goes as the root of the travel; a flip is ~30 deg
}

TEST(Walking, APlantedFootHoldsItsAnchorOnAFastWalk) {
  // There and back at up to 0.45 m/s: the lone stance foot used to be re-placed at the edge of
  // its leg's reach when the body outran it (a planted foot sliding 9 cm a frame). Now it holds
  // until it steps off.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const ThereAndBack walk = thereAndBack(puppet);
  auto motion = computeLegMotion(puppet, kFlatGround, walk.frames, {}, {}, walk.facings);
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, kFlatGround, motion->frames, walk.facings, motion->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m));
  EXPECT_LE(m.plantedSlipP95, 0.004);
  EXPECT_GE(motion->stats.footfalls, 8);
}

TEST(Walking, AFirstKeyFrameWithRestLegsStandsAndStepsOff) {
  // The parser fills a first key frame's unnamed leg angles with the rest angles; those are no
  // pose to hold (straight legs at full stretch could not keep a foot planted a moment).
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  std::vector<KeyFrame> keys(1);
  for (int joint = 7; joint <= 10; ++joint) keys[0].q[configIndexOfJoint(joint)] = puppet.joint(joint).rest;
  const auto trajectory = flatWalk(puppet);
  auto keyed = computeLegMotion(puppet, kFlatGround, trajectory, {}, keys);
  auto plain = computeLegMotion(puppet, kFlatGround, trajectory);
  ASSERT_TRUE(keyed.isOk() && plain.isOk());
  EXPECT_EQ(keyed->stats.plantedFeet, plain->stats.plantedFeet);
  for (size_t i = 0; i < trajectory.size(); ++i) EXPECT_EQ(keyed->frames[i].q, plain->frames[i].q) << i;
  EXPECT_EQ(plain->stats.plantedFeet[1], 3);  // both feet still stand a frame in
}

TEST(Walking, TheLegsOfAFlatWalkHaveNoJumps) {
  // No knee flips, no snapped landings, no leg stretched to full reach as a foot lands or lets
  // go: each gave a jump of 0.3 rad/frame^2 or more. Minimum-jerk steps (legs-8) take the
  // largest accelerations off the ends of a swing: 0.128 before, 0.089 then; 0.062 (legs-9) and
  // 0.060 (legs-10, swings through the joint angles) with the swing smoothing; 0.051 (legs-14,
  // constant-acceleration joint swings, faired between their planted frames).
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto motion = computeLegMotion(puppet, kFlatGround, flatWalk(puppet));
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, kFlatGround, motion->frames, {}, motion->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m));
  EXPECT_LE(m.legSecondDifferenceP99, 0.08);
  EXPECT_LE(m.plantedSlipP95, 0.004);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
}

TEST(Walking, ALongSwingGoesThroughTheJointAnglesAndNeedsNoSmoothing) {
  // A swing the stance leaves time for (at least half the leg's half period) swings through its
  // joint angles from the lift-off angles moving as the stance moved them to the landing pose
  // moving as the stance will (legs-10): the model's own legs, before the swing smoothing, are
  // within issue 13's 0.08 rad/frame^2. A foot carried along its path, the leg following it by
  // the two-link reach, turned fastest where the foot passed under the hip: 0.122 (legs-9), 0.066 now.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  LegMotionSettings unsmoothed;
  unsmoothed.swingSmoothing = 0;
  unsmoothed.fairing.pull = 0;
  auto motion = computeLegMotion(puppet, kFlatGround, flatWalk(puppet), unsmoothed);
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, kFlatGround, motion->frames, {}, motion->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m));
  EXPECT_LE(m.legSecondDifferenceP99, 0.08);
  EXPECT_LE(m.thighCorrelation, -0.3);
  EXPECT_LE(m.plantedSlipP95, 0.004);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_EQ(motion->stats.framesWithLegContact, 0);
  EXPECT_TRUE(motion->stats.framesWithoutFreePose.empty());
}

TEST(Walking, TheLadysStepsSwingThroughTheirJointAnglesToo) {
  // The lady's legs over the same walk: 0.125 rad/frame^2 with the smoothing and 0.212 without
  // it (legs-9); 0.097 and 0.099 now (her short swings still follow their feet's paths).
  const Puppet puppet = shippedScene("meeting").actors[0].puppet;
  LegMotionSettings unsmoothed;
  unsmoothed.swingSmoothing = 0;
  unsmoothed.fairing.pull = 0;
  for (const LegMotionSettings& settings : {LegMotionSettings{}, unsmoothed}) {
    auto motion = computeLegMotion(puppet, kFlatGround, flatWalk(puppet), settings);
    ASSERT_TRUE(motion.isOk()) << motion.status().message();
    const WalkMetrics m = measureWalk(puppet, kFlatGround, motion->frames, {}, motion->stats.plantedFeet);
    SCOPED_TRACE(walkMetricsLine(m) + (settings.swingSmoothing == 0 ? " (unsmoothed)" : ""));
    EXPECT_LE(m.legSecondDifferenceP99, 0.11);
    EXPECT_LE(m.thighCorrelation, -0.3);
    EXPECT_LE(m.plantedSlipP95, 0.004);
    EXPECT_EQ(motion->stats.framesWithLegContact, 0);
  }
}

TEST(GroundStance, AWalkBetweenGroundedKeyFramesFollowsADip) {
  // Two key frames standing on the ground (4 cm over the stance height); between them the
  // planner's straight line passes over a dip 15 cm deep, where its feet hang 19 cm up: the
  // walk goes down into the dip (it used to hang there, too high to be grounded).
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const NamedPolygons dip{{"ground", {{0.0, 0.0}, {4.0, 0.0}, {4.0, 0.25}, {2.5, 0.25}, {1.75, 0.1}, {1.0, 0.25}, {0.0, 0.25}}}};
  const double y = 0.25 + stancePelvisHeight(puppet) + 0.04;
  auto frames = sampleTrajectory(25, 4.0, [&](double t) { return restConfiguration(puppet, 0.5 + 2.5 * t / 4.0, y); });
  std::vector<KeyFrame> keys(2);
  keys[1].time = 4;
  for (KeyFrame& k : keys) k.q[1] = y;
  const auto out = groundTrajectory(puppet, dip, frames, keys, {}, nullptr);
  const GroundSurface surface(dip);
  for (size_t i = 0; i < frames.size(); ++i) {
    const double ground = surface.meanHeight(frames[i].q[0], 0.12, frames[i].q[1] - 0.05, 0.0);
    EXPECT_LT(out[i].q[1] - ground - stancePelvisHeight(puppet), 0.03) << frames[i].t;
  }
  // Without the key frames the middle of the dip is left hanging, as before.
  const auto unkeyed = groundTrajectory(puppet, dip, frames, {}, {}, nullptr);
  const double ground = surface.meanHeight(frames[50].q[0], 0.12, frames[50].q[1] - 0.05, 0.0);
  EXPECT_GT(unkeyed[50].q[1] - ground - stancePelvisHeight(puppet), 0.1);
}

// Issue 13, third round (legs-8): stairs, steps that keep a support, smoother swings.

// The stairs of scenes/stairs.yaml: four 5 cm risers up, a landing, four down (20 cm treads).
const NamedPolygons kStairs{{"stairs",
                             {{0.0, 0.0}, {3.2, 0.0}, {3.2, 0.2}, {2.5, 0.2}, {2.5, 0.25}, {2.3, 0.25}, {2.3, 0.3},
                              {2.1, 0.3}, {2.1, 0.35}, {1.9, 0.35}, {1.9, 0.4}, {1.4, 0.4}, {1.4, 0.35}, {1.2, 0.35},
                              {1.2, 0.3}, {1.0, 0.3}, {1.0, 0.25}, {0.8, 0.25}, {0.8, 0.2}, {0.0, 0.2}}}};

// The scholar's planner line over the stairs: 2.5 m in 10 s at one height (smooth start and stop).
std::vector<TimedConfiguration> stairWalk(const Puppet& puppet) {
  return sampleTrajectory(25, 10.0, [&](double t) { return restConfiguration(puppet, 0.35 + 2.5 * smoothStep(t / 10.0), 0.56); });
}

TEST(GroundStance, TheStanceLeavesAPlantedLegReachAtTheFrictionLean) {
  // A foot planted at the friction cone's lean ahead of (or behind) the hip must be within the
  // leg's hold reach at the stance height, or it cannot hold at all: the stance used to be that
  // of a straight leg at the lean, longer than the hold reach (the knee bent by kHoldBend).
  for (const char* scene : {"bridge", "meeting"}) {
    for (const Actor& actor : shippedScene(scene).actors) {
      const Puppet& puppet = actor.puppet;
      const Joint &thigh = puppet.joint(7), &shin = puppet.joint(8);
      const double height = stancePelvisHeight(puppet);
      const double hipAbove = height + thigh.pivot.y();  // the hip over the surface
      const double ahead = puppet.contact.friction * hipAbove;
      EXPECT_LE(std::hypot(ahead, hipAbove), holdReach(shin)) << actor.name;
      EXPECT_LT(height, walkingPelvisHeight(puppet, std::atan(puppet.contact.friction))) << actor.name;
    }
  }
}

TEST(GroundStance, OverTheStairsAFootUnderTheHipIsInReach) {
  // The pelvis over a stair follows the treads under the stride, but never so high over the
  // lower one that a foot there could not hold: over the mean of two treads a riser apart the
  // lower foot hung out of reach, and the climb was made with both feet in the air.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const auto out = groundTrajectory(puppet, kStairs, stairWalk(puppet), {}, {}, nullptr);
  const GroundSurface surface(kStairs);
  const Joint &thigh = puppet.joint(7), &shin = puppet.joint(8);
  double worst = -1;
  for (const TimedConfiguration& f : out) {
    const double under = *surface.heightBelow(f.q[0], f.q[1]);
    worst = std::max(worst, f.q[1] + thigh.pivot.y() - under - holdReach(shin));
  }
  EXPECT_LE(worst, 0.0);
}

TEST(GroundStance, DownARiserThePelvisIsHeldDownOnlyWhereAStepCanLandBeyondIt) {
  // A level at 0.35 falls by a 5 cm riser at x = 1.5 to 0.30; a slow walk (0.05 m/s) down it,
  // so that the smoothing spans under 2 cm. legs-17 held the pelvis 5 mm over the lowest point
  // within 12 cm of it: from x = 1.38 on it stood over the lower level, 10 cm before a step
  // could land there, and the leg on the upper level folded. Now a lower level ahead holds it
  // down only once a whole sole can stand on it within the friction cone's lean (its middle half
  // a sole past the edge), and only as far as the leg reaches that nearest foothold.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const NamedPolygons step{{"step", {{0.0, 0.0}, {4.0, 0.0}, {4.0, 0.30}, {1.5, 0.30}, {1.5, 0.35}, {0.0, 0.35}}}};
  const double stance = stancePelvisHeight(puppet);
  const auto frames = sampleTrajectory(25, 24.0, [&](double t) {
    return restConfiguration(puppet, 0.9 + 0.05 * t, 0.35 + stance + 0.03);
  });
  const auto out = groundTrajectory(puppet, step, frames, {}, {}, nullptr);
  auto yAt = [&](double x) { return out[static_cast<size_t>(std::lround((x - 0.9) / 0.05 * 25))].q[1]; };
  // 10 cm before the riser: still over the upper level (at most the mean's 6 mm below it).
  EXPECT_GT(yAt(1.40), 0.35 + stance - 0.007);
  // 1 cm before it: over the lower level, higher than legs-17's 5 mm, but no higher than a leg
  // reaches a sole half a sole past the edge (the hold reach less its margin, plus the 5 mm).
  const Joint& shin = puppet.joint(8);
  const Sole sole = soleOfShin(shin);
  const double soleHalf = 0.5 * (sole.toe - sole.heel).norm(), reach = holdReach(shin) - 0.002;
  EXPECT_GT(yAt(1.49), 0.30 + stance + 0.005 + 0.003);
  EXPECT_LT(yAt(1.49), 0.30 + std::sqrt(reach * reach - soleHalf * soleHalf) + 0.005 + 1e-6);
  // Past the riser: the stance over the lower level, as before.
  EXPECT_NEAR(yAt(1.70), 0.30 + stance, 1e-6);
  // Never lower than legs-17 held it.
  const GroundSurface surface(step);
  for (const TimedConfiguration& f : out) {
    if (f.q[0] < 1.4 || f.q[0] > 1.6) continue;  // (the smoothing's reach short of legs-17's own steps)
    const double below = f.q[1] - 0.05;
    const double legs17 = std::min(surface.meanHeight(f.q[0], 0.12, below, 0.0), surface.lowestHeight(f.q[0], 0.12, below, 0.0) + 0.005);
    EXPECT_GE(f.q[1], legs17 + stance - 1e-3) << f.q[0];
  }
}

TEST(Walking, OnTheStairsAFootIsAlwaysDownAndTheLegsStepInOpposition) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  auto motion = computeLegMotion(puppet, kStairs, stairWalk(puppet));
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, kStairs, motion->frames, {}, motion->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m));
  // (91 % within 1 cm, 0 frames airborne; the old stance: 66 frames with both feet in the air)
  EXPECT_GE(m.lowerFootOnSurface, 0.85);
  EXPECT_LE(m.thighCorrelation, -0.3);
  EXPECT_LE(m.plantedSlipP95, 0.004);
  EXPECT_EQ(motion->stats.framesWithLegContact, 0);
  long airborne = 0;  // frames with neither foot planted
  for (size_t i = 1; i < motion->frames.size(); ++i)
    if (motion->stats.plantedFeet[i] == 0) ++airborne;
  EXPECT_LE(airborne, 10);
}

TEST(Walking, AStepLandsBeforeTheFootItLeftBehindMustLetGo) {
  // The lady's short steps: a foot that lifts while the other is still in the air must land
  // before that one, once down, is carried out of its reach (a swing timed only against a
  // planted support let the two feet leave the ground in turn, a cascade of short hops).
  const Puppet puppet = shippedScene("meeting").actors[0].puppet;
  auto motion = computeLegMotion(puppet, kFlatGround, flatWalk(puppet));
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  long airborne = 0;
  for (int p : motion->stats.plantedFeet) airborne += p == 0;
  const WalkMetrics m = measureWalk(puppet, kFlatGround, motion->frames, {}, motion->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m) + " airborne " + std::to_string(airborne));
  EXPECT_LE(airborne, 5);  // 0 (legs-7: 38)
  EXPECT_LE(m.thighCorrelation, -0.3);
}

}  // namespace
}  // namespace sp

namespace sp {
namespace {

// Issue 13, fourth round (legs-10): the pelvis on a slope, a body held up by its skirt.

TEST(GroundStance, OnASlopeThePelvisTurnsByHalfItsAngleAndTheUpperBodyKeepsItsOwn) {
  // The hips follow the deck (the thighs swing about their line instead of both leaning with
  // the slope); the torso turns back by as much. A key frame naming the torso's angle keeps it
  // (relative to the pelvis, as written), one naming the pelvis angle keeps that.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  // Up a ramp of 1 in 5 from x = 0.8 to 1.8, a landing, down from 2.2 to 3.2.
  const NamedPolygons ramp{{"ramp", {{0.0, 0.0}, {4.0, 0.0}, {4.0, 0.25}, {3.2, 0.25}, {2.2, 0.45}, {1.8, 0.45}, {0.8, 0.25}, {0.0, 0.25}}}};
  auto frames = sampleTrajectory(25, 12.0, [&](double t) {
    const double x = 0.3 + 0.8 * t / 3;
    const double rise = std::clamp(std::min(x - 0.8, 3.2 - x) * 0.2, 0.0, 0.2);
    Configuration q = restConfiguration(puppet, x, 0.6 + rise);
    q[configIndexOfJoint(2)] = 0.1;  // the planner's torso, leaning a little
    return q;
  });
  std::vector<KeyFrame> keys(2);
  keys[0].time = 4.48;  // x = 1.49, on the way up
  keys[0].q[configIndexOfJoint(2)] = 0.1;
  keys[1].time = 9.48;  // x = 2.83, on the way down
  keys[1].q[2] = 0.0;
  const auto out = groundTrajectory(puppet, ramp, frames, keys, {}, nullptr);
  const double half = 0.5 * std::atan(0.2);
  auto at = [&](double t) { return out[static_cast<size_t>(std::lround(t * 25))].q; };
  EXPECT_NEAR(at(1.0)[2], 0.0, 1e-9);    // x = 0.57: flat
  EXPECT_NEAR(at(3.0)[2], half, 1e-6);   // x = 1.1: up the ramp, its top turned back
  EXPECT_NEAR(at(8.2)[2], -half, 1e-6);  // x = 2.49: down, turned forwards
  EXPECT_NEAR(at(8.2)[configIndexOfJoint(2)], 0.1 + half, 1e-6);  // the torso turned back by as much
  for (const TimedConfiguration& f : out)
    if (std::fabs(f.t - 4.48) > 0.6) {
      EXPECT_NEAR(f.q[2] + f.q[configIndexOfJoint(2)], 0.1, 1e-9) << f.t;  // the upper body's angle kept
    }
  EXPECT_NEAR(at(4.48)[configIndexOfJoint(2)], 0.1, 1e-12);  // the key's torso angle, to the pelvis
  EXPECT_NEAR(at(4.48)[2], half, 1e-6);                      // while the pelvis still turns
  EXPECT_NEAR(at(9.48)[2], 0.0, 1e-12);                      // the key's pelvis angle
  EXPECT_LT(at(9.0)[2], -0.2 * half);                       // fading in and out around it
}

TEST(GroundStance, OnAStraightSlopeThePelvisStandsAsHighOverTheSurfaceAsOnTheFlat) {
  // Up a ramp of 1 in 5: the stance takes the mean surface under the stride, as on level ground;
  // legs-12 held it down to the lowest point under the stride (2.4 cm lower less the 5 mm slack),
  // crouching both legs. Over a riser the lowest point still holds it down.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const double stance = stancePelvisHeight(puppet);
  const NamedPolygons ramp{{"ramp", {{0.0, 0.0}, {4.0, 0.0}, {4.0, 0.25}, {3.2, 0.25}, {2.2, 0.45}, {1.8, 0.45}, {0.8, 0.25}, {0.0, 0.25}}}};
  const NamedPolygons step{{"step", {{0.0, 0.0}, {4.0, 0.0}, {4.0, 0.35}, {1.5, 0.35}, {1.5, 0.25}, {0.0, 0.25}}}};
  GroundStanceSettings lowestHeld;  // legs-18 lifts the pelvis up a riser as high as this one (riser_test.cpp)
  lowestHeld.riserRiseTo = lowestHeld.riserRiseFrom;
  auto walk = [&](const NamedPolygons& surface, const std::function<double(double)>& heightAt,
                  const GroundStanceSettings& settings) {
    auto frames = sampleTrajectory(25, 6.0, [&](double t) {
      const double x = 0.3 + 0.2 * t;
      return restConfiguration(puppet, x, heightAt(x) + stance + 0.03);  // the planner a little high
    });
    return groundTrajectory(puppet, surface, frames, {}, settings, nullptr);
  };
  const auto onRamp = walk(ramp, [](double x) { return 0.25 + std::clamp((x - 0.8) * 0.2, 0.0, 0.2); }, {});
  const auto onStep = walk(step, [](double x) { return x < 1.5 ? 0.25 : 0.35; }, lowestHeld);
  auto at = [](const std::vector<TimedConfiguration>& out, double t) { return out[static_cast<size_t>(std::lround(t * 25))].q; };
  EXPECT_NEAR(at(onRamp, 1.0)[1] - 0.25, stance, 1e-9);              // x = 0.5, level
  EXPECT_NEAR(at(onRamp, 4.0)[1] - (0.25 + 0.2 * 0.3), stance, 1e-6);  // x = 1.1, on the ramp
  // 5 cm before the riser the lowest point under the stride is the lower level: held 5 mm over
  // it, not at the mean under the stride (3.3 cm over it: 3 of its 9 samples up).
  EXPECT_NEAR(at(onStep, 5.75)[1] - 0.25, stance + 0.005, 1e-3);  // x = 1.45
}

TEST(Walking, TheLadyWalksUpTheBridgesRampInOppositionWithAFootDown) {
  // The lady's skirt hangs to 2.2 cm over her soles' reach: on the meeting's 36 % ramp its hem
  // would enter the deck, so the body holds her up. Held up by whole eighths of the grounding
  // (legs-9) she hung out of her legs' reach: here 30 frames with both feet in the air and a
  // correlation of +0.22 (+0.18 on the meeting). Held up by the least that frees her, her hips
  // turned with the ramp, she steps up it with a foot down: 4 frames airborne, -0.74. Since
  // legs-13 the stance on a straight ramp is the mean surface under the stride, not 5 mm over
  // its lowest point: her hips stand higher on it and her hem clears the deck (2 frames
  // airborne, -0.74).
  const Scene scene = shippedScene("meeting");
  const Puppet& puppet = scene.actors[0].puppet;
  ASSERT_EQ(puppet.name, "lady");
  const NamedPolygons obstacles = sameLayerObstacles(scene, "stage");
  // Her planner line: from the right bank to the top of the bridge, facing left.
  auto frames = sampleTrajectory(25, 4.5, [&](double t) {
    const double u = t / 4.5;
    return restConfiguration(puppet, 2.9 - 1.02 * smoothStep(u), 0.6 + 0.2 * u);
  });
  const std::vector<int> facings(frames.size(), -1);
  std::vector<KeyFrame> keys(2);  // both ends stand on the surface: a walk
  keys[0].q[1] = frames.front().q[1];
  keys[1].time = 4.5;
  keys[1].q[1] = frames.back().q[1];
  auto motion = computeLegMotion(puppet, obstacles, frames, {}, keys, facings);
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const WalkMetrics m = measureWalk(puppet, obstacles, motion->frames, facings, motion->stats.plantedFeet);
  long airborne = 0;
  for (int p : motion->stats.plantedFeet) airborne += p == 0;
  SCOPED_TRACE(walkMetricsLine(m) + " airborne " + std::to_string(airborne));
  EXPECT_EQ(motion->stats.stance.framesHeldByBody, 0);  // the hem clears the deck at the slope's stance
  EXPECT_LE(m.thighCorrelation, -0.3);
  EXPECT_LE(airborne, 10);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_EQ(motion->stats.framesWithLegContact, 0);
}

// Issue 13, legs-14: the swing fairing. A planted leg's angles are the stance's (the hip and
// the hold fix them), so at lift-off and at landing the joint's rate must turn from the
// stance's; the fairing spreads that turn over the swing's frames.

// What a change to the swings must keep of issue 13's targets: no planted foot slides, and the
// legs step in opposition.
void expectStepsKept(const WalkMetrics& m) {
  EXPECT_LE(m.plantedSlipP95, 0.004);
  EXPECT_LE(m.thighCorrelation, -0.3);
}

TEST(Walking, OverTheStairsTheSwingsAreFairedWithinTheIssuesSecondDifference) {
  // Up four 5 cm risers and down four: 0.114 rad/frame^2 (99th percentile) without the fairing,
  // 0.073 with it; the contact, the planted legs and the other figures as they were.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  LegMotionSettings unfairedSettings;
  unfairedSettings.fairing.pull = 0;
  auto faired = computeLegMotion(puppet, kStairs, stairWalk(puppet));
  auto unfaired = computeLegMotion(puppet, kStairs, stairWalk(puppet), unfairedSettings);
  ASSERT_TRUE(faired.isOk() && unfaired.isOk());
  const WalkMetrics m = measureWalk(puppet, kStairs, faired->frames, {}, faired->stats.plantedFeet);
  const WalkMetrics before = measureWalk(puppet, kStairs, unfaired->frames, {}, unfaired->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m) + " | unfaired: " + walkMetricsLine(before));
  EXPECT_GT(before.legSecondDifferenceP99, 0.1);
  EXPECT_LE(m.legSecondDifferenceP99, 0.08);
  expectStepsKept(m);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_EQ(faired->stats.framesWithLegContact, 0);
  expectPlantedLegsUnchanged(*faired, *unfaired, puppet);
  // The swings fold the knee near its stop going up: a faired leg stays inside its limits.
  for (const TimedConfiguration& f : faired->frames)
    for (int joint = 7; joint <= 10; ++joint) {
      const double angle = f.q[configIndexOfJoint(joint)];
      EXPECT_GE(angle, puppet.joint(joint).minAngle - 1e-9) << "t " << f.t << " joint " << joint;
      EXPECT_LE(angle, puppet.joint(joint).maxAngle + 1e-9) << "t " << f.t << " joint " << joint;
    }
}

TEST(Walking, OnAFastThereAndBackTheSwingsAreFairedWithinTheIssuesSecondDifference) {
  // At up to 0.56 m/s a swing lasts about a quarter of a second and lifts in the frame where the
  // other foot lands: 0.083 rad/frame^2 without the fairing, 0.057 with it.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const ThereAndBack walk = thereAndBack(puppet);
  LegMotionSettings unfairedSettings;
  unfairedSettings.fairing.pull = 0;
  auto faired = computeLegMotion(puppet, kFlatGround, walk.frames, {}, {}, walk.facings);
  auto unfaired = computeLegMotion(puppet, kFlatGround, walk.frames, unfairedSettings, {}, walk.facings);
  ASSERT_TRUE(faired.isOk() && unfaired.isOk());
  const WalkMetrics m = measureWalk(puppet, kFlatGround, faired->frames, walk.facings, faired->stats.plantedFeet);
  const WalkMetrics before =
      measureWalk(puppet, kFlatGround, unfaired->frames, walk.facings, unfaired->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m) + " | unfaired: " + walkMetricsLine(before));
  EXPECT_GT(before.legSecondDifferenceP99, 0.08);
  EXPECT_LE(m.legSecondDifferenceP99, 0.07);
  expectStepsKept(m);
  EXPECT_EQ(faired->stats.framesWithLegContact, 0);
  expectPlantedLegsUnchanged(*faired, *unfaired, puppet, walk.facings);
}

// legs-16: on a brisk walk (2.4 m in 4 s, up to 0.9 m/s, as the shipped there-and-back and the
// meeting walk) a swing lasts five or six frames and its foot skims the ground: the fair fill of
// the swing touched the ground near lift-off and landing, and those frames were held back onto
// their own angles, kinks and all. Held just clear of the ground instead, and with the planted
// frame at each end of the swing letting go and taking hold softly (its foot keeps its place on
// the ground and may only rise), the 99th-percentile second difference drops; the contact, the
// stepping and the clearance are kept: 0.218 -> 0.171 rad/frame^2.
TEST(Walking, OnABriskWalkTheSwingsBendJustClearOfTheGroundAndTheirEndsLetGoSoftly) {
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const auto frames = sampleTrajectory(25, 5.0, [&](double t) {
    return restConfiguration(puppet, 0.3 + 2.4 * smoothStep(t / 4.0), 0.6);
  });
  LegMotionSettings legs15;
  legs15.fairing.clearBisections = 0;
  legs15.fairing.releasePull = 0;
  auto now = computeLegMotion(puppet, kFlatGround, frames);
  auto before = computeLegMotion(puppet, kFlatGround, frames, legs15);
  ASSERT_TRUE(now.isOk() && before.isOk());
  const WalkMetrics m = measureWalk(puppet, kFlatGround, now->frames, {}, now->stats.plantedFeet);
  const WalkMetrics b = measureWalk(puppet, kFlatGround, before->frames, {}, before->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m) + " | legs-15: " + walkMetricsLine(b));
  EXPECT_LT(m.legSecondDifferenceP99, 0.85 * b.legSecondDifferenceP99);
  expectStepsKept(m);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_LE(m.lowerFootClearanceP95, 0.01);
  EXPECT_EQ(now->stats.framesWithLegContact, 0);
  expectPlantedLegsUnchanged(*now, *before, puppet);
}

TEST(Walking, OverTheTerrainALegSwingingIntoARockOrTheStepStopsWhereItTouches) {
  // A straight planner line over the terrain's rocks and its 11 cm step. A swing that met a
  // rock or the riser was searched out breadth-first from where the pendulum had put it, and
  // the nearest free grid pose could be tens of degrees from the last frame's (0.166
  // rad/frame^2, 99th percentile); stopped where it touches, as an inelastic contact does
  // (legs-15), 0.133, with the contact and the other figures kept.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  const NamedPolygons terrain = sameLayerObstacles(shippedScene("terrain"), "stage");
  const auto frames = sampleTrajectory(25, 9.0, [&](double t) {
    return restConfiguration(puppet, 0.4 + 2.3 * smoothStep(t / 9.0), 0.6);
  });
  LegMotionSettings stoppedSettings;  // the swings faired as on legs-15, so that only the contact differs
  stoppedSettings.fairing.clearBisections = 0;
  stoppedSettings.fairing.releasePull = 0;
  stoppedSettings.highRiserSteps = false;  // and the step up the riser as before legs-18
  stoppedSettings.stance.riserRiseTo = stoppedSettings.stance.riserRiseFrom;
  LegMotionSettings searchedOut = stoppedSettings;
  searchedOut.stopAtContact = false;
  auto stopped = computeLegMotion(puppet, terrain, frames, stoppedSettings);
  auto searched = computeLegMotion(puppet, terrain, frames, searchedOut);
  ASSERT_TRUE(stopped.isOk() && searched.isOk());
  const WalkMetrics m = measureWalk(puppet, terrain, stopped->frames, {}, stopped->stats.plantedFeet);
  const WalkMetrics before = measureWalk(puppet, terrain, searched->frames, {}, searched->stats.plantedFeet);
  SCOPED_TRACE(walkMetricsLine(m) + " | searched out: " + walkMetricsLine(before));
  EXPECT_GT(before.legSecondDifferenceP99, 0.15);
  EXPECT_LE(m.legSecondDifferenceP99, 0.14);
  expectStepsKept(m);
  EXPECT_GE(m.nearThighRange, 15 * M_PI / 180);
  EXPECT_GE(m.lowerFootOnSurface, 0.9);
  EXPECT_EQ(stopped->stats.framesWithLegContact, 0);
  EXPECT_TRUE(stopped->stats.framesWithoutFreePose.empty());
}

}  // namespace
}  // namespace sp
