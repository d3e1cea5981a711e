// The primary stage's files: one per phase (primary/phase-NN.json: waypoints and planning
// statistics) and the index of them (primary/plan.json). Written by primary; read by secondary
// (waypoints), the report (statistics) and the experiments. Deterministic: the same plan gives
// the same bytes (no wall time in them).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "motion/phase_plan.h"

namespace sp {

inline constexpr const char* kPlanIndexJson = "primary/plan.json";

// Relative path of a phase file ("primary/phase-00.json"; later actors get a name prefix).
std::string phaseFilePath(int actorIndex, const std::string& actorName, int phase);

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

// What a phase file says of itself, beside its waypoints: its numeric statistics by name.
struct PhaseSummary {
  std::string actor;
  int phase = 0;
  std::string planner;
  std::map<std::string, double> stats;
};

// Reads a phase file's summary.
StatusOr<PhaseSummary> readPhaseSummary(const std::string& text);

// primary/plan.json: per actor, its phase files in order with their times.
struct PlanIndex {
  struct Phase {
    std::string file;
    double t0 = 0, t1 = 0;
  };
  struct ActorPhases {
    std::string name;
    std::vector<Phase> phases;
  };
  std::string planner;
  std::vector<ActorPhases> actors;
};

// Canonical JSON text of the plan index.
std::string planIndexJson(const PlanIndex& index);

// Reads the plan index back.
StatusOr<PlanIndex> planIndexFromJson(const std::string& text);

}  // namespace sp
