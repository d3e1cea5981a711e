// The primary stage's per-phase file (primary/phase-NN.json): waypoints and planning statistics.
// Deterministic: the same plan gives the same bytes (no wall time in it).
#pragma once

#include <string>

#include "stages/primary/phase_planner.h"

namespace sp {

// Where a phase sits in the scene.
struct PhaseInfo {
  std::string actor;
  int phase = 0;
  int fromKeyFrame = 0, toKeyFrame = 0;  // 0-based key frame indices
  double t0 = 0, t1 = 0;                 // s
  std::string planner;
  std::vector<std::string> groups;       // pattern group names, in swing order
};

// Canonical JSON text of a solved phase.
std::string phaseFileJson(const PhaseInfo& info, const PhasePlan& plan);

// Reads the waypoints back from a phase file (for later stages, experiments and tests).
StatusOr<std::vector<Waypoint>> readPhaseWaypoints(const std::string& text);

}  // namespace sp
