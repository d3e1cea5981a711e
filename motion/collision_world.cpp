#include "motion/collision_world.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/geometry/shape/convex.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace sp {

Box2 boundsOf(const std::vector<Eigen::Vector2d>& points) {
  Box2 box;
  box.min = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  box.max = -box.min;
  for (auto& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

std::shared_ptr<fcl::CollisionGeometry<double>> makePrism(const Triangle2& t) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (double z : {-1.0, 1.0})
    for (auto& p : t) vertices->emplace_back(p.x(), p.y(), z);
  // Faces: bottom (0 2 1), top (3 4 5), three sides; each face is "count, indices..." (the same
  // for every prism: one list shared by all).
  static const auto faces = std::make_shared<const std::vector<int>>(std::vector<int>{
      3, 0, 2, 1, 3, 3, 4, 5, 4, 0, 1, 4, 3, 4, 1, 2, 5, 4, 4, 2, 0, 3, 5});
  auto convex = std::make_shared<fcl::Convexd>(vertices, 5, faces);
  convex->computeLocalAABB();
  return convex;
}

const fcl::CollisionGeometry<double>* ConvexPiece::geometry() const {
  std::shared_ptr<fcl::CollisionGeometry<double>> made = std::atomic_load(&geometry_);
  if (made) return made.get();
  made = makePrism(triangle);
  std::shared_ptr<fcl::CollisionGeometry<double>> none;
  // Another thread may have made it first: then that one is kept (they are the same prism).
  if (!std::atomic_compare_exchange_strong(&geometry_, &none, made)) return none.get();
  return made.get();
}

double Box2::gap(const Box2& o) const {
  const double dx = std::max({0.0, min.x() - o.max.x(), o.min.x() - max.x()});
  const double dy = std::max({0.0, min.y() - o.max.y(), o.min.y() - max.y()});
  return std::sqrt(dx * dx + dy * dy);
}

double separation(const Triangle2& a, const Triangle2& b) {
  double best = -std::numeric_limits<double>::infinity();
  auto along = [&](const Triangle2& t) {
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector2d edge = t[(e + 1) % 3] - t[e];
      const double length = edge.norm();
      if (length <= 0) continue;
      const Eigen::Vector2d n(-edge.y() / length, edge.x() / length);
      double aMin = n.dot(a[0]), aMax = aMin, bMin = n.dot(b[0]), bMax = bMin;
      for (int k = 1; k < 3; ++k) {
        const double pa = n.dot(a[k]), pb = n.dot(b[k]);
        aMin = std::min(aMin, pa), aMax = std::max(aMax, pa);
        bMin = std::min(bMin, pb), bMax = std::max(bMax, pb);
      }
      best = std::max({best, bMin - aMax, aMin - bMax});
    }
  };
  along(a);
  along(b);
  return best;
}

namespace {

// The prisms share their z range, so two of them touch exactly when their triangles do, and two
// triangles are disjoint exactly when one of their six edge normals separates them: that exact
// 2-D test rejects the disjoint pairs, and FCL decides only the pairs that overlap. (FCL's own
// answer for disjoint pairs is not always right: on these tall, thin prisms it reports contacts
// between triangles up to several millimetres apart, e.g. an arm beside the boiler's rim.)
bool disjoint(const Triangle2& a, const Triangle2& b) { return separation(a, b) > 0; }

ConvexPiece pieceOf(const Triangle2& t) {
  ConvexPiece piece;
  piece.triangle = t;
  piece.box = boundsOf({t[0], t[1], t[2]});
  return piece;
}

fcl::Transform3d planarTransform(const Frame2& frame) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear().topLeftCorner<2, 2>() = frame.linear();
  tf.translation().head<2>() = frame.translation();
  return tf;
}

bool piecesTouch(const ConvexPiece& a, const fcl::Transform3d& ta, const ConvexPiece& b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(a.geometry(), ta, b.geometry(), fcl::Transform3d::Identity(), request, result) > 0;
}

Box2 triangleBox(const Triangle2& t) {
  Box2 box;
  box.min = t[0].cwiseMin(t[1]).cwiseMin(t[2]);
  box.max = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
  return box;
}

Box2 outlineBox(const Frame2& frame, const Polygon& outline) {
  Box2 box;
  box.min = box.max = frame * outline[0];
  for (auto& p : outline) {
    Eigen::Vector2d w = frame * p;
    box.min = box.min.cwiseMin(w);
    box.max = box.max.cwiseMax(w);
  }
  return box;
}

}  // namespace

CollisionWorld::CollisionWorld(const Scene& scene, const std::string& layer, const Puppet& puppet, int facing)
    : kinematics_(puppet), facing_(facing < 0 ? -1 : 1) {
  for (auto& object : scene.objects)
    if (object.layer == layer) addObstacle(object.name, object.outlines);
  addParts();
}

CollisionWorld::CollisionWorld(const std::vector<std::pair<std::string, Polygon>>& obstacles, const Puppet& puppet,
                               int facing)
    : kinematics_(puppet), facing_(facing < 0 ? -1 : 1) {
  for (auto& [name, polygon] : obstacles) addObstacle(name, {polygon});
  addParts();
}

void CollisionWorld::addParts() {
  const Puppet& puppet = kinematics_.puppet();
  for (auto& joint : puppet.joints) {
    std::vector<ConvexPiece> pieces;
    Polygon points = joint.part.outline;
    for (auto& t : triangulatePolygon(joint.part.outline)) pieces.push_back(pieceOf(t));
    // A prop collides as a piece of the part that holds it (docs/puppet-format.md, Props).
    for (const ExtraPart& prop : puppet.props) {
      if (prop.joint != joint.id) continue;
      std::array<Frame2, kJointCount> identity;
      identity.fill(Frame2::Identity());
      const Frame2 local = extraPartFrame(identity, prop, prop.angle);
      for (auto& t : triangulatePolygon(prop.part.outline))
        pieces.push_back(pieceOf({local * t[0], local * t[1], local * t[2]}));
      for (const Eigen::Vector2d& p : prop.part.outline) points.push_back(local * p);
    }
    parts_.push_back(std::move(pieces));
    partPoints_.push_back(std::move(points));
  }
}

void CollisionWorld::addObstacle(const std::string& name, const std::vector<Polygon>& outlines) {
  Obstacle obstacle;
  obstacle.name = name;
  std::vector<Eigen::Vector2d> all;
  for (auto& given : outlines) {
    const Polygon outline = facing_ < 0 ? mirroredAbout(given, 0.0) : given;
    for (auto& t : triangulatePolygon(outline)) obstacle.pieces.push_back(pieceOf(t));
    all.insert(all.end(), outline.begin(), outline.end());
  }
  if (obstacle.pieces.empty()) return;
  obstacle.box = boundsOf(all);
  obstacles_.push_back(std::move(obstacle));
}

Configuration CollisionWorld::own(const Configuration& q) const {
  Configuration out = q;
  if (facing_ < 0) out[0] = -out[0];
  return out;
}

std::array<Frame2, kJointCount> CollisionWorld::partFrames(const Configuration& q) const {
  return kinematics_.jointFrames(own(q));
}

std::pair<int, int> CollisionWorld::firstTouch(const Configuration& q) const {
  auto frames = kinematics_.jointFrames(own(q));
  const auto& joints = kinematics_.puppet().joints;
  for (size_t j = 0; j < joints.size(); ++j) {
    if (partPoints_[j].empty()) continue;
    const int o = partTouch(j, frames[static_cast<size_t>(joints[j].id - 1)], nullptr);
    if (o >= 0) return {static_cast<int>(j), o};
  }
  return {-1, -1};
}

int CollisionWorld::partTouch(size_t j, const Frame2& frame, double* clearance, double* depth) const {
  const Polygon& outline = partPoints_[j];  // the part's outline and its props'
  if (clearance) *clearance = std::numeric_limits<double>::infinity();
  if (outline.empty()) return -1;
  // Keeps the smaller of the clearance so far and the gap between two boxes (only when asked:
  // the gap costs a square root).
  auto keep = [clearance](const Box2& a, const Box2& b) {
    if (clearance) *clearance = std::min(*clearance, a.gap(b));
  };
  const Box2 partBox = outlineBox(frame, outline);
  bool placed = false;  // tf (FCL's pose of the part) is made when first needed
  fcl::Transform3d tf;
  for (size_t o = 0; o < obstacles_.size(); ++o) {
    const Obstacle& obstacle = obstacles_[o];
    if (!partBox.overlaps(obstacle.box)) {
      keep(partBox, obstacle.box);
      continue;
    }
    if (!placed) {
      tf = planarTransform(frame);
      placed = true;
    }
    for (auto& piece : parts_[j]) {
      const Triangle2 world{frame * piece.triangle[0], frame * piece.triangle[1], frame * piece.triangle[2]};
      const Box2 pieceBox = triangleBox(world);
      if (!pieceBox.overlaps(obstacle.box)) {
        keep(pieceBox, obstacle.box);
        continue;
      }
      for (auto& other : obstacle.pieces) {
        if (!pieceBox.overlaps(other.box)) {
          keep(pieceBox, other.box);
          continue;
        }
        const double apart = separation(world, other.triangle);
        if (apart <= 0 && piecesTouch(piece, tf, other)) {
          if (depth) *depth = -apart;
          return static_cast<int>(o);
        }
        if (clearance) *clearance = std::min(*clearance, std::max(apart, 0.0));
      }
    }
  }
  return -1;
}

double CollisionWorld::partClearance(size_t j, const Frame2& frame) const {
  double clearance = 0;
  return partTouch(j, frame, &clearance) >= 0 ? -1 : clearance;
}

double CollisionWorld::partPenetration(size_t j, const Frame2& frame) const {
  double depth = 0;
  return partTouch(j, frame, nullptr, &depth) >= 0 ? depth : -1;
}

double CollisionWorld::partReach(size_t j) const {
  double reach = 0;
  for (const Eigen::Vector2d& p : partPoints_[j]) reach = std::max(reach, p.norm());
  return reach;
}

bool CollisionWorld::touches(const Configuration& q) const { return firstTouch(q).first >= 0; }

std::optional<Contact> CollisionWorld::firstContact(const Configuration& q) const {
  auto [j, o] = firstTouch(q);
  if (j < 0) return std::nullopt;
  const Joint& joint = kinematics_.puppet().joints[static_cast<size_t>(j)];
  return Contact{joint.id, joint.part.name.empty() ? joint.name : joint.part.name,
                 obstacles_[static_cast<size_t>(o)].name};
}

std::optional<std::string> CollisionWorld::polygonContact(const Polygon& given) const {
  const Polygon worldPolygon = facing_ < 0 ? mirroredAbout(given, 0.0) : given;
  for (auto& t : triangulatePolygon(worldPolygon)) {
    ConvexPiece piece = pieceOf(t);
    for (auto& obstacle : obstacles_) {
      if (!piece.box.overlaps(obstacle.box)) continue;
      for (auto& other : obstacle.pieces)
        if (piece.box.overlaps(other.box) && !disjoint(t, other.triangle) &&
            piecesTouch(piece, fcl::Transform3d::Identity(), other))
          return obstacle.name;
    }
  }
  return std::nullopt;
}

}  // namespace sp
