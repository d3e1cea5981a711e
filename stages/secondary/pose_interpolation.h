// Interpolation between two configurations of a puppet: the pelvis position straight, angles the
// short way round. A joint whose limits span less than a full turn can only move inside them, so
// its short way is the direct one; a joint with a full turn or more wraps.
#pragma once

#include <array>

#include "pipeline/scene_model.h"

namespace sp {

class PoseInterpolator {
 public:
  explicit PoseInterpolator(const Puppet& puppet);

  // The pose a fraction s (0..1) of the way from a to b; s = 0 gives a and s = 1 gives b exactly.
  Configuration interpolate(const Configuration& a, const Configuration& b, double s) const;
  // Signed change from a to b of entry i, the way interpolate() moves it.
  double delta(const Configuration& a, const Configuration& b, int i) const;
  // Euclidean configuration-space distance (m and rad mixed, as the planner measures).
  double distance(const Configuration& a, const Configuration& b) const;

 private:
  std::array<double, kDof> low_{}, high_{};
  std::array<bool, kDof> wraps_{};
};

}  // namespace sp
