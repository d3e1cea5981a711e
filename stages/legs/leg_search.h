// Collision correction of one leg (paper section 5.2): a breadth-first search over the leg's
// (thigh, shin) angle plane, outward from a pose that touches an obstacle.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "motion/collision_world.h"
#include "pipeline/scene_model.h"

namespace sp {

// One leg: its thigh joint (a pendulum joint on the pelvis) and its shin joint (a pendulum
// joint on the thigh).
struct Leg {
  int thigh = 0;
  int shin = 0;
};

// The puppet's legs, from its pendulum joints (the scholar: 7-8 and 9-10).
StatusOr<std::vector<Leg>> legsOfPuppet(const Puppet& puppet);

// Named world polygons, one entry per outline (an object with two outlines gives two entries).
using NamedPolygons = std::vector<std::pair<std::string, Polygon>>;

// The outlines of the scene's objects on `layer`: the only ones the actor collides with.
NamedPolygons sameLayerObstacles(const Scene& scene, const std::string& layer);

// Answers "does this leg touch an obstacle" through the primary stage's collision world, built
// over a copy of the puppet in which only this leg's two parts have outlines.
class LegCollisionChecker {
 public:
  LegCollisionChecker(const NamedPolygons& obstacles, const Puppet& puppet, const Leg& leg);

  // The leg's first contact at q, or nothing when the leg is free.
  std::optional<Contact> contact(const Configuration& q) const { return world_.firstContact(q); }
  // True when neither part of the leg touches an obstacle at q.
  bool isFree(const Configuration& q) const { return !world_.touches(q); }
  const Leg& leg() const { return leg_; }
  const Puppet& puppet() const { return world_.kinematics().puppet(); }
  // The world the leg is checked in (only the leg's two parts have outlines there).
  const CollisionWorld& world() const { return world_; }
  // The thigh's and the shin's part indices in `world` (joint order).
  size_t thighPart() const { return thighPart_; }
  size_t shinPart() const { return shinPart_; }

 private:
  Leg leg_;
  CollisionWorld world_;
  size_t thighPart_ = 0, shinPart_ = 0;
};

// The search grid and its bound.
struct LegSearchSettings {
  double gridStep = 0.5 * M_PI / 180;  // rad between neighbouring grid poses
  int maxDepth = 120;                  // rings searched before giving up
};

// The outcome of one search.
struct LegSearchResult {
  bool found = false;
  double thigh = 0, shin = 0;  // relative joint angles of the free pose, rad
  int depth = 0;               // BFS depth (grid steps) of the free pose
  long checks = 0;             // collision checks made
  long proven = 0;             // grid poses known to collide from the memory, not checked again
};

// What one leg's last search proved: the grid poses it found in an obstacle, each with a lower
// bound on how deep in it is, under the body pose the search ran at. A rigid motion that moves
// every point of a convex piece less than its penetration depth into another cannot pull them
// apart, so while the hip, the body's turn and the grid's offset move the leg by less than that,
// the pose is still in the obstacle and the next search does not check it again: a leg held in
// an obstacle over a stretch (no free pose anywhere) is not searched exhaustively at every tick.
struct LegSearchMemory {
  const LegCollisionChecker* checker = nullptr;  // what it was proved against (none: it knows nothing)
  double startThigh = 0, startShin = 0;          // the grid's origin (relative angles), rad
  int bound = 0;                                 // the grid's half width, steps
  double gridStep = 0;
  Eigen::Vector2d hip{0, 0};  // the thigh's pivot, world
  double hipAngle = 0;        // the world angle of the thigh's parent, rad
  // Per grid pose (row-major, thigh index first): a lower bound on its penetration depth, m,
  // negative where it is not known to collide; and whether the shin (not the thigh) is in.
  std::vector<double> depth;
  std::vector<char> byShin;
  std::vector<double> spareDepth;  // the buffers the next search writes into (kept: no allocation per search)
  std::vector<char> spareByShin;
};

// Searches breadth-first (8-neighbour grid, inside the joint limits) outward from the leg
// angles in q; at the first depth holding any free pose, returns the one closest to
// (preferThigh, preferShin), the previous frame's leg angles. With a memory (that of this leg's
// previous search, or an empty one), poses it proves still colliding are not checked again and
// it is replaced by what this search proved; the result is the same as without it.
LegSearchResult searchFreeLegPose(const LegCollisionChecker& checker, const Configuration& q, double preferThigh,
                                  double preferShin, const LegSearchSettings& settings,
                                  LegSearchMemory* memory = nullptr);

// An inelastic contact: the leg moving in a straight line through its (thigh, shin) angles
// from (fromThigh, fromShin) to q's leg angles stops where it first touches an obstacle (under
// q's body pose). The last free pose before that, within 1e-4 rad; nothing when the start is
// not free there.
std::optional<std::pair<double, double>> stopAtContact(const LegCollisionChecker& checker, const Configuration& q,
                                                       double fromThigh, double fromShin);

// Clamps an angle into a joint's limits.
double clampToLimits(const Joint& joint, double angle);

}  // namespace sp
