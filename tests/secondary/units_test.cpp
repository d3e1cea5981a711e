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
