// What planning one phase gives: the waypoints (configuration + swing state), how it ended and
// a record per seeded restart. Written by the primary stage (formats/phase_file.h), read back
// as waypoints by the secondary stage.
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

// One restart.
struct AttemptRecord {
  int attempt = 0;
  std::uint32_t seed = 0;
  long budget = 0;
  long iterations = 0;
  size_t startTree = 0, goalTree = 0;
  long collisionChecks = 0;
  long biasTaken = 0, biasRefused = 0;
  // Biased planner: where the checks went (Q_new' kept / refused, Q_new in EXTEND, CONNECT).
  long checksBiasTaken = 0, checksBiasRefused = 0, checksExtendNew = 0, checksConnect = 0;
  long newSkipped = 0;  // biased: Q_new left unchecked, refused for the reason Q_new' was
  // The work inside the checks (both planners): part-against-obstacles tests made, and those a
  // clearance proved unnecessary.
  long partTests = 0, partsCertified = 0;
  bool solved = false;
  double seconds = 0;  // wall time; never written to a hashed output
};

// How a phase ended.
enum class PhaseOutcome { kSolved, kUnsolved, kInvalidStart, kInvalidGoal, kInterrupted };

// A waypoint: the configuration and the swing state per pattern group.
struct Waypoint {
  Configuration q{};
  std::vector<bool> swingForward;
};

struct PhasePlan {
  PhaseOutcome outcome = PhaseOutcome::kUnsolved;
  std::vector<Waypoint> waypoints;
  std::vector<AttemptRecord> attempts;

  // Totals over the attempts.
  long iterations() const;
  long collisionChecks() const;
  double seconds() const;
};

// Length of a path in configuration space and of the pelvis's track, m.
double configurationPathLength(const std::vector<Waypoint>& path);
double pelvisPathLength(const std::vector<Waypoint>& path);

}  // namespace sp
