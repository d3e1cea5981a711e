// Re-applies the motion pattern along the final, smoothed path: the pattern joints follow the
// primary planner's state machine (SwingPattern: same limits, same pace per distance walked,
// arms in opposition) frame by frame over the whole scene, so the swing runs on across key
// frames. Where a swung arm would touch an obstacle it gives way: its pose is blended back toward
// the smoothed path's own (collision-free) arm pose, to the nearest free blend.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "motion/configuration_validator.h"
#include "motion/swing_pattern.h"
#include "stages/secondary/pose_interpolation.h"

namespace sp {

// A key frame as the swing sees it: its time and the entries it specifies.
struct KeyPin {
  double time = 0;
  std::array<std::optional<double>, kDof> q;
};

// Everything the swing needs, injected.
struct SwingRequest {
  const ConfigurationValidator* validator = nullptr;
  // Per frame, the validator of its facing (empty: `validator` for all). The motion from frame
  // i - 1 to i is checked with frame i - 1's; a turning frame with both.
  std::vector<const ConfigurationValidator*> frameValidators;
  const PoseInterpolator* interpolator = nullptr;
  SwingPattern pattern;
  SwingState initial = 0;            // state at the first frame
  std::vector<double> times;         // per frame, s
  std::vector<Configuration> base;   // per frame: the smoothed path, collision-free motion
  std::vector<KeyPin> keys;          // the actor's key frames, in time order
  double rampSeconds = 0.2;          // shortest time for an arm to go from yielded to followed
  double startBlendSeconds = 0.5;    // time over which the swing takes over from the start pose
};

// The swung frames.
struct SwingResult {
  std::vector<Configuration> frames;
  std::vector<SwingState> states;     // the state machine's state per frame
  std::vector<bool> followed;         // every group at its swung pose (nothing yielded)
  std::vector<std::vector<double>> share;  // per frame and group: 1 followed .. 0 the base pose
};

// Applies the swing; the result's poses and the motions between them are valid whenever the base
// frames' are (a failed motion check pulls the arms back toward the base until it passes).
SwingResult swingAlongPath(const SwingRequest& request);

}  // namespace sp
