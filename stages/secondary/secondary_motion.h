// The secondary stage's work, without files: the primary's per-phase waypoints of one actor become
// one timed, smoothed, swinging pose per frame, with the before/after figures.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/trajectory_file.h"
#include "motion/phase_plan.h"

namespace sp {

// One phase of the primary plan.
struct PhaseWaypoints {
  double t0 = 0, t1 = 0;  // the key frames' times, s
  std::vector<Waypoint> waypoints;
};

// Everything the stage's work needs, injected.
struct SecondaryRequest {
  const Scene* scene = nullptr;
  size_t actor = 0;
  std::vector<PhaseWaypoints> phases;  // one per pair of consecutive key frames
  std::uint32_t seed = 1;              // drives the shortcut sampling
};

// The timed trajectory, or why there is none (a phase whose every smoothing, the planner's own
// path included, cuts into an obstacle between frames).
StatusOr<Trajectory> planSecondaryMotion(const SecondaryRequest& request);

// RMS of the pelvis's jerk (third time derivative of x, y) over frames evenly spaced at 1/fps.
double pelvisJerkRms(const std::vector<Configuration>& frames, double fps);
// Length of the pelvis's track over the frames, m.
double pelvisTrackLength(const std::vector<Configuration>& frames);

}  // namespace sp
