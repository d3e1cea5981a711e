// Plans one phase (the motion between two consecutive key frames) over the puppet's 12 DOF with
// OMPL: the biased planner of ours or OMPL's own RRTConnect, split into seeded restarts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/spaces/RealVectorBounds.h>

#include "stages/primary/configuration_validator.h"
#include "stages/primary/swing_pattern.h"

namespace sp {

// Which planner to run.
enum class PlannerKind { kBiased, kPlain };

// Parses "biased" / "plain".
std::optional<PlannerKind> plannerKindFromName(const std::string& name);
std::string plannerKindName(PlannerKind kind);

// Everything one phase needs, injected.
struct PhaseRequest {
  const ConfigurationValidator* validator = nullptr;
  SwingPattern pattern;        // ignored by the plain planner
  PlannerSettings settings;    // seed, step, iteration budget, restarts
  PlannerKind kind = PlannerKind::kBiased;
  Configuration start{}, goal{};
  int phase = 0;               // phase index, part of the seeds
};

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

// Plans the phase; never throws, never prints.
PhasePlan planPhase(const PhaseRequest& request);

// Bounds of the 12-DOF configuration space: the pelvis on the screen, every angle inside its
// joint's limits (angles do not wrap). Shared by the planners and the secondary smoothing.
ompl::base::RealVectorBounds configurationBounds(const ConfigurationValidator& validator);

// Length of a path in configuration space and of the pelvis's track, m.
double configurationPathLength(const std::vector<Waypoint>& path);
double pelvisPathLength(const std::vector<Waypoint>& path);

}  // namespace sp
