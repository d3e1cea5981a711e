// Turning on a slope (issue 13, legs-17): the puppeteer flips the puppet about the vertical
// through its pelvis. Each facing is grounded in its own frame, where uphill becomes downhill at
// the flip: the pelvis's turn with the slope and the surface under the mirrored feet change
// there. Both are eased through the turn, so the legs do not snap.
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

using legs_testing::polygonOf;
using legs_testing::polygonsOverlap;
using legs_testing::sampleTrajectory;
using legs_testing::shippedScene;

// The lady standing still on the bridge's falling side (x = 1.88, as in the meeting), facing
// `before` for 2 s, then `-before` for 2 s.
struct StandAndTurn {
  std::vector<TimedConfiguration> frames;
  std::vector<int> facings;
  std::vector<KeyFrame> keys;  // both ends stand on the deck
  size_t turn = 50;            // the first frame after the flip
};
StandAndTurn standAndTurn(const Puppet& puppet, int before) {
  StandAndTurn s;
  s.frames = sampleTrajectory(25, 4.0, [&](double) { return restConfiguration(puppet, 1.88, 0.8); });
  for (size_t i = 0; i < s.frames.size(); ++i) s.facings.push_back(i < s.turn ? before : -before);
  s.keys.resize(2);
  s.keys[0].q[1] = 0.8;
  s.keys[1].time = 4.0;
  s.keys[1].q[1] = 0.8;
  return s;
}

// The largest change of a leg joint from one frame to the next, and the largest second
// difference, from frame `first` on.
std::pair<double, double> largestLegJumps(const std::vector<TimedConfiguration>& frames, size_t first) {
  double step = 0, second = 0;
  for (size_t i = first + 1; i < frames.size(); ++i)
    for (int joint = 7; joint <= 10; ++joint) {
      const int d = configIndexOfJoint(joint);
      step = std::max(step, std::fabs(frames[i].q[d] - frames[i - 1].q[d]));
      if (i + 1 < frames.size())
        second = std::max(second, std::fabs(frames[i + 1].q[d] - 2 * frames[i].q[d] + frames[i - 1].q[d]));
    }
  return {step, second};
}

// Frames where a leg part overlaps an obstacle (an independent check on the world outlines).
long framesWithLegOverlap(const Puppet& puppet, const NamedPolygons& obstacles, const std::vector<TimedConfiguration>& frames,
                          const std::vector<int>& facings) {
  const Kinematics kinematics(puppet);
  long count = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::vector<Polygon> outlines = kinematics.worldOutlines(frames[i].q, facings[i]);
    bool touches = false;
    for (int joint = 7; joint <= 10 && !touches; ++joint)
      for (const auto& [name, polygon] : obstacles)
        touches |= polygonsOverlap(outlines[static_cast<size_t>(joint - 1)], polygon);
    count += touches;
  }
  return count;
}

TEST(Turning, OnASlopeTheLegsRunOnThroughTheFlipAndTheFeetSettleOntoTheirMirroredHolds) {
  // Facing left the lady stands uphill, her feet ahead of her on the higher deck; the flip puts
  // them ahead downhill, 2-3 cm over the deck, and her pelvis turns with the slope the other
  // way. Re-solved at once (legs-16) the knees jumped by up to 0.49 rad in a frame; eased, the
  // legs run on and the feet come down onto the deck. The other way round (facing right, then
  // left) the mirrored feet land on higher deck: they rise to it before the flip, never under it.
  const Scene scene = shippedScene("meeting");
  const Puppet& puppet = scene.actors[0].puppet;
  ASSERT_EQ(puppet.name, "lady");
  const NamedPolygons obstacles = sameLayerObstacles(scene, "stage");
  LegMotionSettings atOnce;
  atOnce.turnEase = 0;
  for (int before : {-1, 1}) {
    SCOPED_TRACE("facing " + std::to_string(before) + " before the turn");
    const StandAndTurn s = standAndTurn(puppet, before);
    auto eased = computeLegMotion(puppet, obstacles, s.frames, {}, s.keys, s.facings);
    auto snapped = computeLegMotion(puppet, obstacles, s.frames, atOnce, s.keys, s.facings);
    ASSERT_TRUE(eased.isOk()) << eased.status().message();
    ASSERT_TRUE(snapped.isOk()) << snapped.status().message();
    // From 1 s on (standing on the slope from the first frame, the feet settle onto it there).
    const auto [easedStep, easedSecond] = largestLegJumps(eased->frames, 25);
    const auto [snappedStep, snappedSecond] = largestLegJumps(snapped->frames, 25);
    SCOPED_TRACE("eased " + std::to_string(easedStep) + " " + std::to_string(easedSecond) + ", at once " +
                 std::to_string(snappedStep) + " " + std::to_string(snappedSecond));
    EXPECT_GT(snappedStep, 0.2);  // the snap this fixes
    EXPECT_LT(easedStep, 0.06);
    EXPECT_LT(easedSecond, 0.04);
    // The pelvis, in the puppet's own frame (as q keeps it), comes upright through the flip.
    EXPECT_LT(std::fabs(eased->frames[s.turn].q[2] - eased->frames[s.turn - 1].q[2]), 0.01);
    EXPECT_GT(std::fabs(snapped->frames[s.turn].q[2] - snapped->frames[s.turn - 1].q[2]), 0.15);
    // Both feet stay planted through the turn and stand on the deck once it is over, as they
    // would have at once; no leg enters the deck on the way.
    for (size_t i = 1; i < s.frames.size(); ++i) EXPECT_EQ(eased->stats.plantedFeet[i], 3) << i;
    for (int joint = 7; joint <= 10; ++joint) {
      const int d = configIndexOfJoint(joint);
      EXPECT_NEAR(eased->frames.back().q[d], snapped->frames.back().q[d], 1e-3) << joint;
      EXPECT_NEAR(eased->frames.front().q[d], snapped->frames.front().q[d], 1e-9) << joint;
    }
    EXPECT_EQ(eased->stats.framesWithLegContact, 0);
    EXPECT_EQ(framesWithLegOverlap(puppet, obstacles, eased->frames, s.facings), 0);
    const WalkMetrics m = measureWalk(puppet, obstacles, eased->frames, s.facings, eased->stats.plantedFeet);
    SCOPED_TRACE(walkMetricsLine(m));
    EXPECT_GE(m.lowerFootOnSurface, 0.9);
  }
}

TEST(GroundStance, AtATurnTheGroundingsJumpIsEasedOutEitherSideOfTheFlip) {
  // Three frames a side of a turn whose grounding jumps by 0.2 rad in θ: the easing takes half
  // of the jump up before the flip and half after, none outside its window; the planner's pose
  // and a key frame naming θ are kept.
  const Puppet puppet = shippedScene("bridge").actors[0].puppet;
  std::vector<TimedConfiguration> planned, grounded;
  for (int i = 0; i < 20; ++i) {
    Configuration q = restConfiguration(puppet, 1.0, 0.8);
    planned.push_back({i * 0.04, q});
    q[1] = 0.6;
    q[2] = i < 10 ? 0.1 : -0.1;
    grounded.push_back({i * 0.04, q});
  }
  std::vector<size_t> segmentOf(20, 0);
  std::fill(segmentOf.begin() + 10, segmentOf.end(), 1);
  const NamedPolygons none;
  std::vector<TimedConfiguration> eased = grounded;
  EXPECT_GT(easeStanceAcrossTurns(puppet, {none, none}, segmentOf, planned, {}, 0.2, eased), 0);
  EXPECT_NEAR(eased[9].q[2], eased[10].q[2], 0.01);
  EXPECT_NEAR(eased[9].q[2] + eased[10].q[2], 0.0, 1e-9);  // the midway pose, either side
  EXPECT_NEAR(eased[4].q[2], 0.1, 1e-12);                   // 0.22 s before the turn: outside
  EXPECT_NEAR(eased[15].q[2], -0.1, 1e-12);
  for (size_t i = 1; i < 20; ++i) EXPECT_LT(std::fabs(eased[i].q[2] - eased[i - 1].q[2]), 0.06) << i;
  for (const TimedConfiguration& f : eased) EXPECT_EQ(f.q[1], 0.6);  // no jump in y: y untouched
  // A key frame naming θ at the turn keeps it there.
  std::vector<KeyFrame> keys(1);
  keys[0].time = 0.38;
  keys[0].q[2] = 0.1;
  std::vector<TimedConfiguration> keyed = grounded;
  easeStanceAcrossTurns(puppet, {none, none}, segmentOf, planned, keys, 0.2, keyed);
  EXPECT_NEAR(keyed[9].q[2], 0.1, 0.01);  // 0.02 s from the key: almost all of it kept
  // Without a turn, or with no time to ease over, nothing changes.
  std::vector<TimedConfiguration> same = grounded;
  EXPECT_EQ(easeStanceAcrossTurns(puppet, {none, none}, std::vector<size_t>(20, 0), planned, {}, 0.2, same), 0);
  EXPECT_EQ(easeStanceAcrossTurns(puppet, {none, none}, segmentOf, planned, {}, 0.0, same), 0);
  for (size_t i = 0; i < 20; ++i) EXPECT_EQ(same[i].q, grounded[i].q);
}

}  // namespace
}  // namespace sp
