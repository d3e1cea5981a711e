// A timed configuration path (the secondary stage's frames) and a smooth sampler over it, so
// the legs can follow the pelvis at an internal time step finer than the output frames.
#pragma once

#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

// One frame of a trajectory: a time and a full configuration.
struct TimedConfiguration {
  double t = 0;       // s
  Configuration q{};  // x, y, theta, joints 2..10 (m, rad)
};

// Cubic spline through the frames (C2, "not-a-knot" ends, so it reproduces any cubic motion
// exactly and its acceleration, which drives the pendulums, does not depend on the frame rate
// beyond O(h^2)); before the first and after the last frame it goes on at the end velocity.
class TimedPathSampler {
 public:
  // The frames must have strictly increasing times (at least one frame).
  explicit TimedPathSampler(std::vector<TimedConfiguration> frames);

  // The configuration at time t.
  Configuration at(double t) const;
  double startTime() const { return frames_.front().t; }
  double endTime() const { return frames_.back().t; }
  const std::vector<TimedConfiguration>& frames() const { return frames_; }

 private:
  std::vector<TimedConfiguration> frames_;
  std::vector<Configuration> second_;  // d2q/dt2 of the spline at each frame
};

}  // namespace sp
