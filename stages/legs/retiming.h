// Retiming along a fixed path around moving obstacles: the path-velocity decomposition of
// Kant & Zucker, "Toward efficient trajectory planning: the path-velocity decomposition"
// (IJRR 5(3), 1986). The path is kept; only where along it the actor is at each frame changes,
// so it waits, slows down or hurries to stay clear and still reaches its key frames on time.
#pragma once

#include <functional>
#include <vector>

namespace sp {

struct RetimingRequest {
  // Frames of the film (and of the path, sampled at the original timing: frame i at position i).
  long frames = 0;
  // Frames whose position must stay their own index (the key frames and the path's ends).
  std::vector<long> anchors;
  int substeps = 8;       // positions per frame of path the search distinguishes
  double maxSpeed = 2;    // at most this many frames of path per frame
  int maxSpeedChange = 1;  // substeps per frame a frame's speed may differ from the last's (0: any)
  double smoothness = 2;  // weight of a change of speed against a frame of lag
  // Whether the actor may be at path position `position` (in frames, fractional) at frame `frame`.
  std::function<bool(long frame, double position)> clear;
};

enum class RetimingOutcome {
  kUnchanged,  // the original timing is clear: every position is its frame
  kRetimed,    // a clear timing was found
  kBlocked,    // none: `blockedFrame` is the first frame no clear timing gets past
};

struct Retiming {
  RetimingOutcome outcome = RetimingOutcome::kUnchanged;
  std::vector<double> position;  // per frame, path position in frames (non-decreasing)
  long blockedFrame = -1;        // when blocked: the first frame that cannot be reached clear
  long framesChanged = 0;        // frames whose position is not their own index
};

// The clear timing that stays closest to the original (least lag, fewest changes of speed),
// found by dynamic programming over (frame, position, speed) between consecutive anchors. The
// speed changes gradually (maxSpeedChange) where that finds a timing, else freely. Deterministic.
Retiming retimeAlongPath(const RetimingRequest& request);

}  // namespace sp
