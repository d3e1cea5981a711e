#include "pipeline/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp {

// A puppet whose parts are unit squares, with pivots chosen so poses are easy to compute by hand.
Puppet handPuppet() {
  Puppet p;
  p.name = "hand";
  for (int id = 1; id <= kJointCount; ++id) {
    Joint j;
    j.id = id;
    j.name = "j" + std::to_string(id);
    static const int kParents[] = {0, 0, 1, 2, 3, 2, 5, 1, 7, 1, 9};  // the paper's Figure 4
    j.parent = kParents[id];
    j.pivot = {0, id == 1 ? 0 : -1};
    j.minAngle = -M_PI;
    j.maxAngle = M_PI;
    j.part.outline = {{0, 0}, {1, 0}, {1, 1}};
    p.joints.push_back(j);
  }
  return p;
}

TEST(Kinematics, PelvisTranslatesAndTurns) {
  Kinematics k(handPuppet());
  Configuration q{};
  q[0] = 2;
  q[1] = 3;
  q[2] = M_PI / 2;
  auto frames = k.jointFrames(q);
  Eigen::Vector2d p = frames[0] * Eigen::Vector2d(1, 0);
  EXPECT_NEAR(p.x(), 2, 1e-12);
  EXPECT_NEAR(p.y(), 4, 1e-12);
}

TEST(Kinematics, ChainOfTwoJointsMatchesHandComputation) {
  // Joint 3's parent is 2, joint 2's parent is 1; each pivot is (0, -1) in its parent's frame.
  Kinematics k(handPuppet());
  Configuration q{};
  q[configIndexOfJoint(2)] = M_PI / 2;  // torso turned 90 deg: its frame x axis points up
  q[configIndexOfJoint(3)] = M_PI / 2;  // the arm turns another 90 deg
  // Joint 2 pivot: (0,-1) in pelvis frame = (0,-1). Joint 3 pivot: (0,-1) in joint 2's frame,
  // which is rotated 90 deg: (0,-1) -> (1, 0); so joint 3 sits at (1, -1), turned 180 deg.
  Eigen::Vector2d pivot3 = k.pivotWorld(q, 3);
  EXPECT_NEAR(pivot3.x(), 1, 1e-12);
  EXPECT_NEAR(pivot3.y(), -1, 1e-12);
  EXPECT_NEAR(k.worldAngle(q, 3), M_PI, 1e-12);
  // Outline point (1, 0) of part 3 -> pivot + R(180) (1,0) = (0, -1).
  auto outlines = k.worldOutlines(q);
  EXPECT_NEAR(outlines[2][1].x(), 0, 1e-12);
  EXPECT_NEAR(outlines[2][1].y(), -1, 1e-12);
}

TEST(Kinematics, RestConfigurationUsesRestAngles) {
  Puppet p = handPuppet();
  p.joints[3].rest = 0.25;
  Configuration q = restConfiguration(p, 1, 2);
  EXPECT_EQ(q[0], 1);
  EXPECT_EQ(q[1], 2);
  EXPECT_EQ(q[configIndexOfJoint(4)], 0.25);
}

TEST(Kinematics, FacingLeftIsTheMirrorImageAboutThePelvisVertical) {
  Kinematics k(handPuppet());
  Configuration q{};
  q[0] = 2.0, q[1] = 1.0, q[2] = 0.3;
  q[configIndexOfJoint(3)] = 0.7;
  q[configIndexOfJoint(7)] = -0.4;
  const auto right = k.jointFrames(q), left = k.jointFrames(q, -1);
  const std::vector<Polygon> outlinesRight = k.worldOutlines(q), outlinesLeft = k.worldOutlines(q, -1);
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector2d p(0.3, -0.2);
    const Eigen::Vector2d a = right[static_cast<size_t>(j)] * p, b = left[static_cast<size_t>(j)] * p;
    EXPECT_NEAR(b.x(), 2 * q[0] - a.x(), 1e-12) << j;
    EXPECT_NEAR(b.y(), a.y(), 1e-12) << j;
    // The mirrored outline runs the other way round, so its winding (signed area) is kept.
    const Polygon& r = outlinesRight[static_cast<size_t>(j)];
    const Polygon& l = outlinesLeft[static_cast<size_t>(j)];
    ASSERT_EQ(l.size(), r.size());
    for (size_t v = 0; v < r.size(); ++v) EXPECT_NEAR(l[r.size() - 1 - v].x(), 2 * q[0] - r[v].x(), 1e-12);
    double areaR = 0, areaL = 0;
    for (size_t v = 0; v < r.size(); ++v) {
      const size_t w = (v + 1) % r.size();
      areaR += r[v].x() * r[w].y() - r[w].x() * r[v].y();
      areaL += l[v].x() * l[w].y() - l[w].x() * l[v].y();
    }
    EXPECT_NEAR(areaL, areaR, 1e-12) << j;
  }
  EXPECT_EQ(k.jointFrames(q, 1)[4].matrix(), right[4].matrix());  // facing right is the puppet as drawn
}

}  // namespace sp
