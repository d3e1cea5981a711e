// Unit tests of the secondary stage's pieces: interpolation, timing, the trajectory file.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/trajectory_file.h"
#include "pipeline/kinematics.h"
#include "secondary_test_support.h"
#include "stages/parse/scene_parser.h"
#include "stages/secondary/path_timing.h"
#include "stages/secondary/pose_interpolation.h"

namespace sp {
namespace {

// A puppet whose pelvis theta may turn all the way round, and whose other joints are limited.
Puppet turningPuppet() {
  Puppet p;
  for (int id = 1; id <= kJointCount; ++id) {
    Joint j;
    j.id = id;
    j.minAngle = id == 1 ? -M_PI : -1.0;
    j.maxAngle = id == 1 ? M_PI : 1.0;
    p.joints.push_back(j);
  }
  return p;
}

TEST(PoseInterpolation, AnglesGoTheShortWayRoundWhereTheLimitsAllowAFullTurn) {
  Puppet puppet = turningPuppet();
  PoseInterpolator interpolator(puppet);
  Configuration a{}, b{};
  a[2] = 3.0;   // theta just short of +pi
  b[2] = -3.0;  // just past -pi: 0.28 rad away the short way
  a[4] = 0.9;   // a limited joint: straight, never round
  b[4] = -0.9;
  Configuration mid = interpolator.interpolate(a, b, 0.5);
  EXPECT_NEAR(std::abs(mid[2]), M_PI, 1e-12);
  EXPECT_NEAR(mid[4], 0.0, 1e-12);
  EXPECT_NEAR(interpolator.delta(a, b, 2), 2 * M_PI - 6.0, 1e-12);
  Configuration quarter = interpolator.interpolate(a, b, 0.25);
  EXPECT_GT(quarter[2], 3.0);  // moving up toward +pi, not down through 0
  EXPECT_LE(quarter[2], M_PI);
  EXPECT_EQ(interpolator.interpolate(a, b, 0.0), a);
  EXPECT_EQ(interpolator.interpolate(a, b, 1.0), b);
}

TEST(PathTiming, EaseStartsAndEndsAtRestAndLinearIsUniform) {
  EXPECT_EQ(easedProgress(0, Easing::kEase), 0);
  EXPECT_EQ(easedProgress(1, Easing::kEase), 1);
  EXPECT_NEAR(easedProgress(0.5, Easing::kEase), 0.5, 1e-12);
  const double h = 1e-4;
  EXPECT_LT(easedProgress(h, Easing::kEase) / h, 1e-6);            // zero speed at the start
  EXPECT_LT((1 - easedProgress(1 - h, Easing::kEase)) / h, 1e-6);  // and at the end
  for (double u = 0; u < 1; u += 0.01) EXPECT_LE(easedProgress(u, Easing::kEase), easedProgress(u + 0.01, Easing::kEase));
  EXPECT_NEAR(easedProgress(0.3, Easing::kLinear), 0.3, 1e-15);
  EXPECT_FALSE(easingFromName("bouncy").isOk());
}

TEST(PathTiming, WalkingPaceRampsAreShortAndBoundedByAShareOfAShortPhase) {
  EXPECT_DOUBLE_EQ(walkRampShare(10), 0.05);  // 0.5 s of a 10 s phase
  EXPECT_DOUBLE_EQ(walkRampShare(4), 0.125);
  EXPECT_DOUBLE_EQ(walkRampShare(2), 0.25);
  EXPECT_DOUBLE_EQ(walkRampShare(0.8), 0.25);  // a short phase ramps over a quarter each way
  EXPECT_EQ(*easingFromName("walk"), Easing::kWalk);
  EXPECT_EQ(phaseProgress(0.3, Easing::kWalk, 10), walkingPaceProgress(0.3, 0.05));
}

TEST(PathTiming, WalkingPaceStartsAndEndsAtRestAndHoldsASteadySpeedBetween) {
  for (double r : {0.05, 0.125, 0.25, 0.5}) {
    SCOPED_TRACE(r);
    EXPECT_EQ(walkingPaceProgress(0, r), 0);  // exact at both key frames
    EXPECT_EQ(walkingPaceProgress(1, r), 1);
    EXPECT_EQ(walkingPaceProgress(-0.1, r), 0);
    EXPECT_EQ(walkingPaceProgress(1.1, r), 1);
    const double h = 1e-5;
    auto speed = [&](double u) { return (walkingPaceProgress(u + h, r) - walkingPaceProgress(u - h, r)) / (2 * h); };
    auto acceleration = [&](double u) {
      return (walkingPaceProgress(u + h, r) - 2 * walkingPaceProgress(u, r) + walkingPaceProgress(u - h, r)) / (h * h);
    };
    EXPECT_LT(walkingPaceProgress(h, r) / h, 1e-6);            // zero speed at the start
    EXPECT_LT((1 - walkingPaceProgress(1 - h, r)) / h, 1e-6);  // and at the end
    const double pace = 1 / (1 - r);
    double fastest = 0, previous = 0;
    for (int i = 1; i <= 2000; ++i) {
      const double u = i / 2000.0, p = walkingPaceProgress(u, r);
      EXPECT_GT(p, previous) << u;  // progress always moves on
      previous = p;
      if (u < 1) fastest = std::max(fastest, speed(u));
    }
    EXPECT_NEAR(fastest, pace, 1e-6);  // the peak is the steady pace: 1 / (1 - r) times the mean
    EXPECT_LE(fastest, 2.0 + 1e-6);
    if (r < 0.5) {
      EXPECT_NEAR(speed(0.5), pace, 1e-6);  // steady between the ramps
      EXPECT_NEAR(speed(r + 0.5 * (1 - 2 * r)), speed(0.5), 1e-6);
    }
    // Zero acceleration at the key frames and where each ramp meets the steady pace (no jump:
    // the speed ramps along the smootherstep), and a bounded one between.
    const double a = 1e-3;
    EXPECT_NEAR(acceleration(a), 0, 1e-3 * pace / (r * r));
    EXPECT_NEAR(acceleration(r - a), 0, 1e-3 * pace / (r * r));
    EXPECT_NEAR(acceleration(1 - r + a), 0, 1e-3 * pace / (r * r));
    EXPECT_NEAR(acceleration(1 - a), 0, 1e-3 * pace / (r * r));
    EXPECT_NEAR(acceleration(r / 2), 1.875 * pace / r, 1e-3 * pace / r);  // the smootherstep's steepest
    EXPECT_NEAR(acceleration(1 - r / 2), -1.875 * pace / r, 1e-3 * pace / r);
  }
  // The bridge's 10 s phase walks 1.05 times the mean pace; smootherstep easing peaks at 1.875.
  EXPECT_NEAR((walkingPaceProgress(0.5 + 1e-6, 0.05) - walkingPaceProgress(0.5 - 1e-6, 0.05)) / 2e-6, 1 / 0.95, 1e-6);
}

TEST(PathTiming, OnlyAGroundedPhaseThatTravelsWalks) {
  EXPECT_EQ(phaseEasing(Easing::kWalk, true, 1.0), Easing::kWalk);
  EXPECT_EQ(phaseEasing(Easing::kWalk, false, 1.0), Easing::kEase);    // held up by its rod
  EXPECT_EQ(phaseEasing(Easing::kWalk, true, 0.005), Easing::kEase);   // a bow on the spot
  EXPECT_EQ(phaseEasing(Easing::kLinear, true, 0.0), Easing::kLinear);
  EXPECT_EQ(phaseEasing(Easing::kEase, true, 1.0), Easing::kEase);
}

TEST(PathTiming, AWalkingPhaseReachesItsKeyFramesExactly) {
  Puppet puppet = turningPuppet();
  PoseInterpolator interpolator(puppet);
  Configuration a{}, b{};
  b[0] = 2.0;
  ArcLengthPath path({a, b}, interpolator);
  std::vector<double> times;
  for (int i = 0; i <= 100; ++i) times.push_back(3 + i * 0.04);  // 3 s to 7 s
  std::vector<double> measures = phaseMeasures(path, 3, 7, times, Easing::kWalk);
  EXPECT_EQ(measures.front(), 0);
  EXPECT_EQ(measures.back(), path.length());
  // 0.5 s ramps: 12.5 frames; between them the steps are all 2 m / 3.5 s (the steady pace).
  for (size_t i = 14; i + 14 < measures.size(); ++i) EXPECT_NEAR(measures[i + 1] - measures[i], 0.04 * 2 / 3.5, 1e-12);
  auto poses = samplePhase(path, 3, 7, {3, 5, 7}, Easing::kWalk);
  EXPECT_EQ(poses[0], a);
  EXPECT_NEAR(poses[1][0], 1.0, 1e-12);  // symmetric: half way at half time
  EXPECT_EQ(poses[2], b);
}

TEST(PathTiming, FramesRunFromFirstToLastKeyFrameInclusive) {
  auto times = frameTimes({0, 4, 8}, 25);
  ASSERT_EQ(times.size(), 201u);
  EXPECT_EQ(times[100], 4.0);
  EXPECT_EQ(times.back(), 8.0);
  EXPECT_NEAR(times[37], 37 / 25.0, 1e-12);
  auto offGrid = frameTimes({0.5, 1.01}, 25);  // 1.01 is between frames 12 (0.98) and 13 (1.02)
  ASSERT_EQ(offGrid.size(), 14u);  // 13 on the grid, then 1.01 itself
  EXPECT_NEAR(offGrid[12], 0.5 + 12 / 25.0, 1e-12);
  EXPECT_EQ(offGrid.back(), 1.01);
}

TEST(PathTiming, PosesAreSpacedByPelvisArcLength) {
  Puppet puppet = turningPuppet();
  PoseInterpolator interpolator(puppet);
  Configuration a{}, b{}, c{};
  b[0] = 1.0;  // 1 m, then 3 m further on
  c[0] = 4.0;
  ArcLengthPath path({a, b, c}, interpolator);
  EXPECT_NEAR(path.length(), 4.0, 1e-12);
  EXPECT_NEAR(path.at(2.0)[0], 2.0, 1e-12);
  auto poses = samplePhase(path, 10, 12, {10, 11, 12}, Easing::kLinear);
  EXPECT_EQ(poses[0], a);
  EXPECT_NEAR(poses[1][0], 2.0, 1e-12);  // half the time, half the arc (not the middle vertex)
  EXPECT_EQ(poses[2], c);
}

TEST(TrajectoryFile, RoundTripsToTheSameBytes) {
  Trajectory t;
  t.actor = "scholar";
  t.fps = 25;
  t.groups = {"near_arm", "far_arm"};
  for (int i = 0; i < 3; ++i) {
    TrajectoryFrame f;
    f.t = i / 25.0;
    for (int k = 0; k < kDof; ++k) f.q[static_cast<size_t>(k)] = 0.1 * k + 0.01 * i + 1.0 / 3;
    f.swing = {"forward", i == 2 ? "forward" : "back"};
    f.followed = i != 1;
    t.frames.push_back(f);
  }
  t.stats.pathLengthBefore = 1.25;
  t.stats.pelvisJerkAfter = 0.5;
  t.stats.swingFollowedShare = 2.0 / 3;
  t.stats.smoothing = {"shortcut+bspline"};
  std::string text = trajectoryToJson(t);
  auto back = trajectoryFromJson(text);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->frames[1].q, t.frames[1].q);
  EXPECT_FALSE(back->frames[1].followed);
  EXPECT_EQ(back->frames[2].swing[1], "forward");
  EXPECT_EQ(trajectoryToJson(*back), text);
  EXPECT_FALSE(trajectoryFromJson("{\"format\": \"something-else/1\"}").isOk());
}

}  // namespace
}  // namespace sp
