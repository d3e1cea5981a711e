// Whether a configuration is allowed: joints inside their limits, pelvis on the screen, and no
// part touching a same-layer obstacle (parts may overlap each other, as real puppets do).
#pragma once

#include <string>

#include "motion/collision_world.h"

namespace sp {

class ConfigurationValidator {
 public:
  ConfigurationValidator(const CollisionWorld& world, Eigen::Vector2d screenSize)
      : world_(world), screen_(std::move(screenSize)) {}

  // True when q is valid.
  bool valid(const Configuration& q) const;
  // The part of `valid` before any collision test: the pelvis on the screen, joints in limits.
  bool withinLimits(const Configuration& q) const;
  // Empty when q is valid, else why not ("part 'skirt' touches 'boiler'", ...).
  std::string explain(const Configuration& q) const;

  const CollisionWorld& world() const { return world_; }
  const Eigen::Vector2d& screen() const { return screen_; }

 private:
  const CollisionWorld& world_;
  Eigen::Vector2d screen_;
};

}  // namespace sp
