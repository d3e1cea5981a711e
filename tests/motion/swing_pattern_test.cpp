// The swing state machine: pace, opposition, turning at the limits, followers.
#include <gtest/gtest.h>

#include "motion/swing_pattern.h"

namespace sp {
namespace {

SwingPattern twoArms() {
  MotionPattern m;
  m.stride = 0.7;
  m.groups = {{"near", {3, 4}, {{-0.5, 0.5}, {0.0, 0.4}}, true}, {"far", {5, 6}, {{-0.5, 0.5}, {0.0, 0.4}}, false}};
  return SwingPattern::fromScene(m);
}

TEST(SwingPattern, ShoulderMovesFourAmplitudesPerStrideInOpposition) {
  SwingPattern p = twoArms();
  Configuration from{}, to{};
  to[0] = 0.05;  // the body moves 5 cm
  SwingState s = p.initialState();
  EXPECT_EQ(s, 1u);  // near forward, far back
  p.follow(from.data(), to.data(), s);
  const double expected = 4 * 0.5 / 0.7 * 0.05;
  EXPECT_NEAR(to[configIndexOfJoint(3)], expected, 1e-12);
  EXPECT_NEAR(to[configIndexOfJoint(5)], -expected, 1e-12);
  // Forearms follow the shoulder's place in its range.
  EXPECT_NEAR(to[configIndexOfJoint(4)], 0.4 * (expected + 0.5) / 1.0, 1e-12);
  EXPECT_NEAR(to[configIndexOfJoint(6)], 0.4 * (-expected + 0.5) / 1.0, 1e-12);
}

TEST(SwingPattern, TurnsAtTheLimitAndReflects) {
  SwingPattern p = twoArms();
  Configuration from{}, to{};
  from[configIndexOfJoint(3)] = 0.45;
  from[configIndexOfJoint(5)] = -0.45;
  to[1] = 0.035;  // moving up also counts as travel: 0.1 rad of swing
  SwingState s = p.initialState();
  p.follow(from.data(), to.data(), s);
  EXPECT_NEAR(to[configIndexOfJoint(3)], 0.45, 1e-12);  // 0.45 + 0.1 -> bounced off 0.5 back to 0.45
  EXPECT_NEAR(to[configIndexOfJoint(5)], -0.45, 1e-12);
  EXPECT_EQ(s, 2u);  // both turned: near now back, far forward
}

TEST(SwingPattern, NoTravelNoSwing) {
  SwingPattern p = twoArms();
  Configuration from{}, to{};
  from[configIndexOfJoint(3)] = 0.2;
  to[configIndexOfJoint(3)] = -0.3;  // plain EXTEND wanted to move the arm; the body did not move
  SwingState s = p.initialState();
  p.follow(from.data(), to.data(), s);
  EXPECT_NEAR(to[configIndexOfJoint(3)], 0.2, 1e-12);
}

TEST(SwingPattern, OutsideTheRangeHeadsBackIn) {
  SwingPattern p = twoArms();
  Configuration from{}, to{};
  from[configIndexOfJoint(3)] = 0.9;  // left there by an unbiased step
  to[0] = 0.07;
  SwingState s = p.initialState();
  p.follow(from.data(), to.data(), s);
  EXPECT_NEAR(to[configIndexOfJoint(3)], 0.9 - 4 * 0.5 / 0.7 * 0.07, 1e-12);
  EXPECT_EQ(s & 1u, 0u);
  EXPECT_EQ(p.turned(to.data(), 1u) & 1u, 0u);  // the turning rule alone agrees
}

}  // namespace
}  // namespace sp
