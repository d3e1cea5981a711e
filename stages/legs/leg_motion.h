// The lower body rebuilt (paper section 5): the planner's leg angles are discarded, each leg
// segment swings as a damped pendulum driven by its pivot, and a leg that ends up in a
// same-layer obstacle is moved to the nearest free grid pose by a breadth-first search.
#pragma once

#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "motion/timed_path.h"
#include "pipeline/scene_model.h"
#include "stages/legs/leg_pendulum.h"
#include "stages/legs/leg_search.h"

namespace sp {

struct LegMotionSettings {
  double internalStep = 1e-3;  // s: the pendulum's integration step, independent of the fps
  int contactEvery = 10;       // internal steps between collision corrections (10 ms)
  LegSearchSettings search;
  Eigen::Vector2d gravity = kGravity;
};

struct LegMotionStats {
  long frames = 0;
  long framesCorrected = 0;     // output frames whose legs the correction moved since the last frame
  long searches = 0;            // leg searches run (one per colliding leg at a tick or frame)
  long searchesFound = 0;       // ... that found a free pose
  double meanBfsDepth = 0;      // over the searches that found one, grid steps
  int maxBfsDepth = 0;
  long collisionChecks = 0;     // leg poses tested by the searches
  std::vector<long> framesWithoutFreePose;  // output frames where a search gave up (planner legs kept)
  long framesWithLegContact = 0;  // output frames whose final legs still touch an obstacle (should be 0)
};

struct LegMotion {
  std::vector<TimedConfiguration> frames;  // the input frames with joints 7-10 rebuilt
  LegMotionStats stats;
};

// Rebuilds the legs of every frame of `trajectory` (times strictly increasing) for `puppet`
// among `obstacles`. Deterministic.
StatusOr<LegMotion> computeLegMotion(const Puppet& puppet, const NamedPolygons& obstacles,
                                     const std::vector<TimedConfiguration>& trajectory,
                                     const LegMotionSettings& settings = {});

// The stats as motion.json records them.
nlohmann::json legMotionStatsJson(const LegMotionStats& stats);

}  // namespace sp
