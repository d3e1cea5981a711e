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

 private:
  Leg leg_;
  CollisionWorld world_;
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
};

// Searches breadth-first (8-neighbour grid, inside the joint limits) outward from the leg
// angles in q; at the first depth holding any free pose, returns the one closest to
// (preferThigh, preferShin), the previous frame's leg angles.
LegSearchResult searchFreeLegPose(const LegCollisionChecker& checker, const Configuration& q, double preferThigh,
                                  double preferShin, const LegSearchSettings& settings);

// Clamps an angle into a joint's limits.
double clampToLimits(const Joint& joint, double angle);

}  // namespace sp
