// The collision world of one actor: the obstacles on its layer and its parts, as FCL convex
// prisms (each outline is ear-clipped into triangles, each triangle extruded along z). Pairs of
// triangles an exact 2-D separating-axis test shows disjoint never reach FCL.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "motion/triangulate.h"
#include "pipeline/kinematics.h"
#include "pipeline/scene_model.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace sp {

// An axis-aligned box in the screen plane.
struct Box2 {
  Eigen::Vector2d min{0, 0}, max{0, 0};
  bool overlaps(const Box2& o) const {
    return min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() && o.min.y() <= max.y();
  }
  // Euclidean gap between the boxes (0 when they overlap): a lower bound on the distance between
  // any two sets inside them.
  double gap(const Box2& o) const;
};

// Bounding box of points.
Box2 boundsOf(const std::vector<Eigen::Vector2d>& points);

// One convex piece: a triangle and its FCL prism. The prism is made the first time a query
// needs it (most pieces of a large obstacle are only ever rejected by their boxes).
struct ConvexPiece {
  Triangle2 triangle;
  Box2 box;
  // The prism over `triangle`, made on first use (safe to call from several threads).
  const fcl::CollisionGeometry<double>* geometry() const;

 private:
  mutable std::shared_ptr<fcl::CollisionGeometry<double>> geometry_;
};

// A static obstacle: the triangles of all its outlines, in world space.
struct Obstacle {
  std::string name;
  Box2 box;
  std::vector<ConvexPiece> pieces;
};

// Which part touched which obstacle.
struct Contact {
  int jointId = 0;
  std::string partName;
  std::string obstacleName;
};

// Obstacles of one layer plus the actor's parts; answers "does this pose touch anything".
class CollisionWorld {
 public:
  // Takes the objects whose layer is `layer`; the others never collide. With `facing` -1 the
  // world answers for the puppet facing left (its mirror image about the pelvis's vertical):
  // it holds the obstacles mirrored about x = 0 and places the puppet at -x (the same contacts).
  CollisionWorld(const Scene& scene, const std::string& layer, const Puppet& puppet, int facing = 1);
  // For tests and the 3-DOF robot: explicit obstacles (world polygons) and a puppet.
  CollisionWorld(const std::vector<std::pair<std::string, Polygon>>& obstacles, const Puppet& puppet,
                 int facing = 1);

  // The first contact of any part at q with any obstacle, or nothing when q is free.
  std::optional<Contact> firstContact(const Configuration& q) const;
  // True when any part at q touches an obstacle (firstContact without building its names).
  bool touches(const Configuration& q) const;
  // The joint frames of q in this world's own coordinates (mirrored for a left-facing world), as
  // `partClearance` takes them.
  std::array<Frame2, kJointCount> partFrames(const Configuration& q) const;
  // 1, or -1 for a world of the puppet facing left.
  int facing() const { return facing_; }
  // Lower bound on the distance from part `index` (in joint order) placed at `frame` to every
  // obstacle, or a negative value when the part touches one (the same decision as `touches`).
  double partClearance(size_t index, const Frame2& frame) const;
  // Part `index` placed at `frame`: negative when it touches no obstacle (the same decision as
  // `touches`), else the penetration depth of the first pair of triangles found touching: while
  // every point of the part moves less than that, the pair cannot come apart.
  double partPenetration(size_t index, const Frame2& frame) const;
  // The farthest point of part `index` (its props included) from its joint's pivot, m.
  double partReach(size_t index) const;
  // Number of parts (joint order, as `partClearance` indexes them).
  size_t partCount() const { return parts_.size(); }
  // True when a world-space polygon touches an obstacle (used for tests and probes; the
  // polygon is in the scene's coordinates whatever the facing).
  std::optional<std::string> polygonContact(const Polygon& worldPolygon) const;

  // The obstacles in this world's own coordinates (mirrored about x = 0 when facing left).
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const Kinematics& kinematics() const { return kinematics_; }

 private:
  void addObstacle(const std::string& name, const std::vector<Polygon>& outlines);
  // The pieces of every joint's part, with the props it holds.
  void addParts();
  // Index of the first part (in joint order) touching an obstacle and that obstacle, or -1.
  std::pair<int, int> firstTouch(const Configuration& q) const;
  // Part `j` at `frame` against the obstacles in order: the index of the first it touches, or -1.
  // When `clearance` is given it receives a lower bound on the distance to all of them (when
  // none is touched); when `depth` is, the penetration depth of the touching pair (when one is).
  int partTouch(size_t j, const Frame2& frame, double* clearance, double* depth = nullptr) const;

  // q in this world's coordinates (x negated when facing left).
  Configuration own(const Configuration& q) const;

  Kinematics kinematics_;
  int facing_ = 1;
  std::vector<Obstacle> obstacles_;
  std::vector<std::vector<ConvexPiece>> parts_;  // per joint id - 1, in the joint's frame (props included)
  std::vector<Polygon> partPoints_;              // per joint id - 1: its outline's and its props' points
};

// Largest separation of two triangles along their six edge normals: positive means disjoint and
// then it is a lower bound on their distance; at most 0 when they overlap.
double separation(const Triangle2& a, const Triangle2& b);

// FCL prism (z in [-1, 1]) over a triangle.
std::shared_ptr<fcl::CollisionGeometry<double>> makePrism(const Triangle2& triangle);

}  // namespace sp
