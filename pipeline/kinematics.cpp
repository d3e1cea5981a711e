#include "pipeline/kinematics.h"

#include <algorithm>
#include <functional>
#include <set>

namespace sp {

Kinematics::Kinematics(const Puppet& puppet) : puppet_(puppet) {
  std::set<int> placed;
  std::function<void(int)> place = [&](int id) {
    if (placed.count(id)) return;
    int parent = puppet_.joint(id).parent;
    if (parent != 0) place(parent);
    placed.insert(id);
    order_.push_back(id);
  };
  for (auto& joint : puppet_.joints) place(joint.id);
}

std::array<Frame2, kJointCount> Kinematics::jointFrames(const Configuration& q) const {
  std::array<Frame2, kJointCount> frames;
  for (int id : order_) {
    const Joint& joint = puppet_.joint(id);
    double angle = q[static_cast<size_t>(configIndexOfJoint(id))];
    Frame2 frame = Frame2::Identity();
    if (joint.parent == 0) {
      frame.translate(Eigen::Vector2d(q[0], q[1]));
    } else {
      frame = frames[static_cast<size_t>(joint.parent - 1)];
      frame.translate(joint.pivot);
    }
    frame.rotate(angle);
    frames[static_cast<size_t>(id - 1)] = frame;
  }
  return frames;
}

std::array<Frame2, kJointCount> Kinematics::jointFrames(const Configuration& q, int facing) const {
  std::array<Frame2, kJointCount> frames = jointFrames(q);
  if (facing < 0)
    for (Frame2& frame : frames) frame = mirroredAbout(frame, q[0]);
  return frames;
}

std::vector<Polygon> Kinematics::worldOutlines(const Configuration& q, int facing) const {
  std::vector<Polygon> outlines = worldOutlines(q);
  if (facing < 0)
    for (Polygon& outline : outlines) outline = mirroredAbout(outline, q[0]);
  return outlines;
}

Frame2 mirroredAbout(const Frame2& frame, double axisX) {
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(0, 0) = -1;
  mirror(0, 2) = 2 * axisX;
  Frame2 out;
  out.matrix() = mirror * frame.matrix();
  return out;
}

Polygon mirroredAbout(const Polygon& polygon, double axisX) {
  Polygon out(polygon.rbegin(), polygon.rend());
  for (Eigen::Vector2d& p : out) p.x() = 2 * axisX - p.x();
  return out;
}

std::vector<Polygon> Kinematics::worldOutlines(const Configuration& q) const {
  auto frames = jointFrames(q);
  std::vector<Polygon> outlines;
  outlines.reserve(kJointCount);
  for (auto& joint : puppet_.joints) {
    const Frame2& frame = frames[static_cast<size_t>(joint.id - 1)];
    Polygon world;
    world.reserve(joint.part.outline.size());
    for (auto& p : joint.part.outline) world.push_back(frame * p);
    outlines.push_back(std::move(world));
  }
  return outlines;
}

Eigen::Vector2d Kinematics::pivotWorld(const Configuration& q, int jointId) const {
  return jointFrames(q)[static_cast<size_t>(jointId - 1)].translation();
}

double Kinematics::worldAngle(const Configuration& q, int jointId) const {
  double angle = 0;
  for (int id = jointId; id != 0; id = puppet_.joint(id).parent) angle += q[static_cast<size_t>(configIndexOfJoint(id))];
  return angle;
}

Frame2 extraPartFrame(const std::array<Frame2, kJointCount>& jointFrames, const ExtraPart& extra, double angle) {
  Frame2 frame = jointFrames[static_cast<size_t>(extra.joint - 1)];
  frame.translate(extra.at);
  frame.rotate(angle);
  return frame;
}

Polygon extraPartOutline(const ExtraPart& extra, const Frame2& frame) {
  Polygon world;
  world.reserve(extra.part.outline.size());
  for (const Eigen::Vector2d& p : extra.part.outline) world.push_back(frame * p);
  if (frame.linear().determinant() < 0) std::reverse(world.begin(), world.end());
  return world;
}

Configuration restConfiguration(const Puppet& puppet, double x, double y) {
  Configuration q{};
  q[0] = x;
  q[1] = y;
  for (auto& joint : puppet.joints) q[static_cast<size_t>(configIndexOfJoint(joint.id))] = joint.rest;
  q[2] = 0;
  return q;
}

}  // namespace sp
