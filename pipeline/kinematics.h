// Forward kinematics of a puppet: joint frames and world-space part outlines for a configuration.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

using Frame2 = Eigen::Transform<double, 2, Eigen::Isometry>;

// Computes world frames of the ten joints. A joint's frame is its parent's frame, moved to the
// pivot and turned by the joint's angle; the pelvis frame is at (x, y), turned by theta.
class Kinematics {
 public:
  explicit Kinematics(const Puppet& puppet);

  // worldFromJoint[i] for joint id i + 1.
  std::array<Frame2, kJointCount> jointFrames(const Configuration& q) const;
  // The frames of the puppet facing `facing`: 1 as drawn (towards +x), -1 its mirror image about
  // the vertical through the pelvis (the puppeteer's flip; q keeps the puppet's own angles).
  std::array<Frame2, kJointCount> jointFrames(const Configuration& q, int facing) const;
  // World-space outline of every part, index = joint id - 1.
  std::vector<Polygon> worldOutlines(const Configuration& q) const;
  // The same facing `facing` (mirrored outlines keep their winding).
  std::vector<Polygon> worldOutlines(const Configuration& q, int facing) const;
  // World position of a joint's pivot.
  Eigen::Vector2d pivotWorld(const Configuration& q, int jointId) const;
  // The joint's absolute angle in the world (sum of angles down from the pelvis).
  double worldAngle(const Configuration& q, int jointId) const;
  const Puppet& puppet() const { return puppet_; }

 private:
  Puppet puppet_;
  std::vector<int> order_;  // joint ids, parents before children
};

// A frame mirrored about the vertical line x = axisX (a reflection: its linear part has det -1).
Frame2 mirroredAbout(const Frame2& frame, double axisX);
// A polygon mirrored about x = axisX, its points in reverse order (the winding kept).
Polygon mirroredAbout(const Polygon& polygon, double axisX);

// The frame of an extra part (a prop or a dangling part) turned by `angle` in the frame of the
// joint that carries it: that joint's world frame (from `jointFrames`), moved to `at`, turned.
Frame2 extraPartFrame(const std::array<Frame2, kJointCount>& jointFrames, const ExtraPart& extra, double angle);
// The world outline of an extra part at `frame` (a mirrored frame gives the mirrored outline,
// its points in reverse order so the winding is kept).
Polygon extraPartOutline(const ExtraPart& extra, const Frame2& frame);

// A configuration with every joint at its rest angle and the pelvis at (x, y, 0).
Configuration restConfiguration(const Puppet& puppet, double x, double y);

}  // namespace sp
