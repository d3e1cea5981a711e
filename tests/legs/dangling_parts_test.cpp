// Dangling parts (issue 14): the pendulum of section 5.1 hung from a joint's part, driven by its
// pivot's motion; soft limits; the 1-D search that keeps it out of same-layer obstacles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "legs_test_support.h"
#include "pipeline/kinematics.h"
#include "stages/legs/dangling_parts.h"

namespace sp {
namespace {

using legs_testing::polygonsOverlap;
using legs_testing::sampleTrajectory;
using legs_testing::shippedScene;

constexpr double kDeg = M_PI / 180;

// The shipped scholar with a 10 cm tassel hanging from his torso at (0, 0.2) (joint 2's frame).
Puppet scholarWithTassel(double minDeg = -80, double maxDeg = 80) {
  static const Puppet scholar = shippedScene("there-and-back").actors[0].puppet;
  Puppet puppet = scholar;
  ExtraPart tassel;
  tassel.joint = 2;
  tassel.at = {0.0, 0.2};
  tassel.minAngle = minDeg * kDeg;
  tassel.maxAngle = maxDeg * kDeg;
  tassel.pendulum = {0.05, 1.5};
  tassel.part.name = "tassel";
  tassel.part.outline = {{-0.005, 0.0}, {-0.005, -0.1}, {0.005, -0.1}, {0.005, 0.0}};
  puppet.dangling.push_back(tassel);
  return puppet;
}

// The pelvis x: at rest until 0.5 s, accelerating at `accel` for `t1`, braking as long, at rest.
double pelvisX(double t, double accel, double t1 = 0.3) {
  const double u = t - 0.5;
  if (u <= 0) return 1.0;
  if (u <= t1) return 1.0 + 0.5 * accel * u * u;
  const double x1 = 0.5 * accel * t1 * t1;
  if (u <= 2 * t1) return 1.0 + x1 + accel * t1 * (u - t1) - 0.5 * accel * (u - t1) * (u - t1);
  return 1.0 + 2 * x1;
}

std::vector<TimedConfiguration> pushedSideways(const Puppet& puppet, double accel, double duration = 4.0,
                                               double fps = 25) {
  return sampleTrajectory(fps, duration, [&](double t) { return restConfiguration(puppet, pelvisX(t, accel), 0.6); });
}

std::vector<double> tasselAngles(const DanglingMotion& motion) {
  std::vector<double> a;
  for (const auto& frame : motion.angles) a.push_back(frame.at(0));
  return a;
}

double maxAbs(const std::vector<double>& v, size_t from, size_t to) {
  double m = 0;
  for (size_t i = from; i < to && i < v.size(); ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

TEST(DanglingParts, HangsStillFromAStillPivot) {
  const Puppet puppet = scholarWithTassel();
  auto motion = computeDanglingMotion(puppet, {}, pushedSideways(puppet, 0.0, 2.0));
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  EXPECT_LT(maxAbs(tasselAngles(*motion), 0, 100), 1e-9);
}

TEST(DanglingParts, APivotAcceleratedSidewaysMakesItSwingBack) {
  const Puppet puppet = scholarWithTassel();
  auto motion = computeDanglingMotion(puppet, {}, pushedSideways(puppet, 3.0));
  ASSERT_TRUE(motion.isOk()) << motion.status().message();
  const std::vector<double> a = tasselAngles(*motion);
  // Accelerating towards +x (frames 13-20, t 0.52-0.8 s) the tassel trails: its bob towards -x,
  // a negative angle, about atan(3 / 9.81) = 17 deg about which it swings.
  const double during = *std::min_element(a.begin() + 13, a.begin() + 21);
  EXPECT_LT(during, -8 * kDeg);
  EXPECT_GT(during, -40 * kDeg);
  // Braking, it swings forwards past the vertical.
  EXPECT_GT(*std::max_element(a.begin() + 21, a.begin() + 40), 8 * kDeg);
}

TEST(DanglingParts, DampingDecaysTheSwing) {
  const Puppet puppet = scholarWithTassel();
  auto motion = computeDanglingMotion(puppet, {}, pushedSideways(puppet, 3.0));
  ASSERT_TRUE(motion.isOk());
  const std::vector<double> a = tasselAngles(*motion);
  const double early = maxAbs(a, 30, 45), late = maxAbs(a, 85, 100);  // after the pivot stopped at 1.1 s
  EXPECT_GT(early, 5 * kDeg);
  // Damping c = 1.5/s: the amplitude falls as e^(-c t / 2), to about 0.2 over the 2.2 s
  // between the windows (frames sample the peaks only roughly).
  EXPECT_LT(late, early / 3);
  // Less damping keeps more of the swing.
  Puppet light = puppet;
  light.dangling[0].pendulum.damping = 0.3;
  auto lightMotion = computeDanglingMotion(light, {}, pushedSideways(light, 3.0));
  ASSERT_TRUE(lightMotion.isOk());
  EXPECT_GT(maxAbs(tasselAngles(*lightMotion), 85, 100), 2 * late);
}

TEST(DanglingParts, LimitsAreSoftAndHold) {
  // The push that swings it to 46 deg when free: with limits [-30, 30] it stays inside them.
  // Sampled at 200 frames/s to see how the swing turns at the limit.
  DanglingSettings hard;
  hard.softZone = 0;
  const Puppet puppet = scholarWithTassel(-30, 30);
  const auto frames = pushedSideways(puppet, 3.0, 2.0, 200);
  auto soft = computeDanglingMotion(puppet, {}, frames);
  auto stopped = computeDanglingMotion(puppet, {}, frames, {}, hard);
  ASSERT_TRUE(soft.isOk() && stopped.isOk());
  const std::vector<double> s = tasselAngles(*soft), h = tasselAngles(*stopped);
  EXPECT_LE(maxAbs(s, 0, s.size()), 30 * kDeg + 1e-9);
  EXPECT_LE(maxAbs(h, 0, h.size()), 30 * kDeg + 1e-9);
  EXPECT_GT(maxAbs(h, 0, h.size()), 30 * kDeg - 1e-6);  // the hard stop is reached
  EXPECT_GT(maxAbs(s, 0, s.size()), 15 * kDeg);         // the soft zone still lets it swing far
  // The hard stop kills the swing's velocity in one step: a spike in the angle's second
  // difference; the soft limit turns it over several frames.
  auto jerk = [](const std::vector<double>& v) {
    double m = 0;
    for (size_t i = 1; i + 1 < v.size(); ++i) m = std::max(m, std::abs(v[i + 1] - 2 * v[i] + v[i - 1]));
    return m;
  };
  EXPECT_LT(jerk(s), 0.5 * jerk(h)) << jerk(s) << " vs " << jerk(h);
}

TEST(DanglingParts, KeepsOutOfSameLayerObstacles) {
  const Puppet puppet = scholarWithTassel();
  const auto frames = pushedSideways(puppet, 3.0);
  // Braking, the tassel swings forwards over the pivot's resting place: a post stands there.
  const double stopX = pelvisX(10, 3.0);
  const double pivotY = Kinematics(puppet).jointFrames(frames.back().q)[1].translation().y() + 0.2;
  const Polygon post = {{stopX + 0.03, pivotY - 0.09}, {stopX + 0.06, pivotY - 0.09}, {stopX + 0.06, pivotY - 0.01},
                        {stopX + 0.03, pivotY - 0.01}};
  auto overlaps = [&](const DanglingMotion& m) {
    long n = 0;
    for (size_t i = 0; i < frames.size(); ++i)
      n += polygonsOverlap(danglingOutline(puppet, 0, frames[i].q, 1, m.angles[i][0]), post);
    return n;
  };
  auto free = computeDanglingMotion(puppet, {}, frames);
  ASSERT_TRUE(free.isOk());
  ASSERT_GT(overlaps(*free), 0) << "the test needs a swing that reaches the post";
  auto blocked = computeDanglingMotion(puppet, {{"post", post}}, frames);
  ASSERT_TRUE(blocked.isOk());
  EXPECT_EQ(overlaps(*blocked), 0);
  EXPECT_GT(blocked->stats.searchesFound, 0);
  EXPECT_EQ(blocked->stats.framesWithContact, 0);
  // It rests against the post, not thrown away from it: the nearest free angle.
  double nearest = 0;
  for (size_t i = 0; i < frames.size(); ++i) nearest = std::max(nearest, blocked->angles[i][0]);
  EXPECT_GT(nearest, 8 * kDeg);
}

TEST(DanglingParts, FacingLeftSwingsTheMirrorWay) {
  // Walking to -x while facing left is walking forwards in the puppet's own frame: the same
  // angles as walking to +x facing right.
  const Puppet puppet = scholarWithTassel();
  const auto right = pushedSideways(puppet, 3.0);
  std::vector<TimedConfiguration> left = right;
  for (TimedConfiguration& f : left) f.q[0] = 2.0 - f.q[0];
  auto a = computeDanglingMotion(puppet, {}, right);
  auto b = computeDanglingMotion(puppet, {}, left, std::vector<int>(left.size(), -1));
  ASSERT_TRUE(a.isOk() && b.isOk());
  for (size_t i = 0; i < right.size(); ++i) EXPECT_NEAR(a->angles[i][0], b->angles[i][0], 1e-9) << i;
}

TEST(DanglingParts, Deterministic) {
  const Puppet puppet = scholarWithTassel();
  const auto frames = pushedSideways(puppet, 3.0);
  auto a = computeDanglingMotion(puppet, {}, frames), b = computeDanglingMotion(puppet, {}, frames);
  ASSERT_TRUE(a.isOk() && b.isOk());
  EXPECT_EQ(a->angles, b->angles);
}

}  // namespace
}  // namespace sp
