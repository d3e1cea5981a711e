// Plans one phase (the motion between two consecutive key frames) over the puppet's 12 DOF with
// OMPL: the biased planner of ours or OMPL's own RRTConnect, split into seeded restarts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "motion/configuration_validator.h"
#include "motion/phase_plan.h"
#include "motion/swing_pattern.h"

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

// Plans the phase; never throws, never prints.
PhasePlan planPhase(const PhaseRequest& request);

}  // namespace sp
