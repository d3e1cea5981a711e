#include "stages/primary/collision_world.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/geometry/shape/convex.h>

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
  // Faces: bottom (0 2 1), top (3 4 5), three sides; each face is "count, indices...".
  auto faces = std::make_shared<std::vector<int>>(std::vector<int>{
      3, 0, 2, 1, 3, 3, 4, 5, 4, 0, 1, 4, 3, 4, 1, 2, 5, 4, 4, 2, 0, 3, 5});
  auto convex = std::make_shared<fcl::Convexd>(vertices, 5, faces);
  convex->computeLocalAABB();
  return convex;
}

namespace {

ConvexPiece pieceOf(const Triangle2& t) {
  ConvexPiece piece;
  piece.triangle = t;
  piece.box = boundsOf({t[0], t[1], t[2]});
  piece.geometry = makePrism(t);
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
  return fcl::collide(a.geometry.get(), ta, b.geometry.get(), fcl::Transform3d::Identity(), request, result) > 0;
}

}  // namespace

CollisionWorld::CollisionWorld(const Scene& scene, const std::string& layer, const Puppet& puppet)
    : kinematics_(puppet) {
  for (auto& object : scene.objects)
    if (object.layer == layer) addObstacle(object.name, object.outlines);
  for (auto& joint : kinematics_.puppet().joints) {
    std::vector<ConvexPiece> pieces;
    for (auto& t : triangulatePolygon(joint.part.outline)) pieces.push_back(pieceOf(t));
    parts_.push_back(std::move(pieces));
  }
}

CollisionWorld::CollisionWorld(const std::vector<std::pair<std::string, Polygon>>& obstacles, const Puppet& puppet)
    : kinematics_(puppet) {
  for (auto& [name, polygon] : obstacles) addObstacle(name, {polygon});
  for (auto& joint : kinematics_.puppet().joints) {
    std::vector<ConvexPiece> pieces;
    for (auto& t : triangulatePolygon(joint.part.outline)) pieces.push_back(pieceOf(t));
    parts_.push_back(std::move(pieces));
  }
}

void CollisionWorld::addObstacle(const std::string& name, const std::vector<Polygon>& outlines) {
  Obstacle obstacle;
  obstacle.name = name;
  std::vector<Eigen::Vector2d> all;
  for (auto& outline : outlines) {
    for (auto& t : triangulatePolygon(outline)) obstacle.pieces.push_back(pieceOf(t));
    all.insert(all.end(), outline.begin(), outline.end());
  }
  if (obstacle.pieces.empty()) return;
  obstacle.box = boundsOf(all);
  obstacles_.push_back(std::move(obstacle));
}

std::pair<int, int> CollisionWorld::firstTouch(const Configuration& q) const {
  auto frames = kinematics_.jointFrames(q);
  const auto& joints = kinematics_.puppet().joints;
  for (size_t j = 0; j < joints.size(); ++j) {
    const auto& outline = joints[j].part.outline;
    if (outline.empty()) continue;
    const Frame2& frame = frames[static_cast<size_t>(joints[j].id - 1)];
    Box2 partBox;
    partBox.min = partBox.max = frame * outline[0];
    for (auto& p : outline) {
      Eigen::Vector2d w = frame * p;
      partBox.min = partBox.min.cwiseMin(w);
      partBox.max = partBox.max.cwiseMax(w);
    }
    fcl::Transform3d tf = planarTransform(frame);
    for (size_t o = 0; o < obstacles_.size(); ++o) {
      const Obstacle& obstacle = obstacles_[o];
      if (!partBox.overlaps(obstacle.box)) continue;
      for (auto& piece : parts_[j]) {
        Box2 pieceBox = boundsOf({frame * piece.triangle[0], frame * piece.triangle[1], frame * piece.triangle[2]});
        if (!pieceBox.overlaps(obstacle.box)) continue;
        for (auto& other : obstacle.pieces) {
          if (!pieceBox.overlaps(other.box)) continue;
          if (piecesTouch(piece, tf, other)) return {static_cast<int>(j), static_cast<int>(o)};
        }
      }
    }
  }
  return {-1, -1};
}

bool CollisionWorld::touches(const Configuration& q) const { return firstTouch(q).first >= 0; }

std::optional<Contact> CollisionWorld::firstContact(const Configuration& q) const {
  auto [j, o] = firstTouch(q);
  if (j < 0) return std::nullopt;
  const Joint& joint = kinematics_.puppet().joints[static_cast<size_t>(j)];
  return Contact{joint.id, joint.part.name.empty() ? joint.name : joint.part.name,
                 obstacles_[static_cast<size_t>(o)].name};
}

std::optional<std::string> CollisionWorld::polygonContact(const Polygon& worldPolygon) const {
  for (auto& t : triangulatePolygon(worldPolygon)) {
    ConvexPiece piece = pieceOf(t);
    for (auto& obstacle : obstacles_) {
      if (!piece.box.overlaps(obstacle.box)) continue;
      for (auto& other : obstacle.pieces)
        if (piece.box.overlaps(other.box) && piecesTouch(piece, fcl::Transform3d::Identity(), other))
          return obstacle.name;
    }
  }
  return std::nullopt;
}

}  // namespace sp
