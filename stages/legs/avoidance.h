// Prioritised planning in time for an actor with `avoid`: the actors it avoids already have
// their final motion; this one keeps its path and is retimed along it (stages/legs/retiming.h)
// so that no part of it touches theirs in any frame, then its legs are rebuilt. Legs the
// pendulum swings into another actor send the search round again with those moments forbidden.
#pragma once

#include <string>
#include <vector>

#include "stages/legs/leg_motion.h"
#include "stages/legs/moving_obstacles.h"

namespace sp {

struct AvoidanceRequest {
  const Puppet* puppet = nullptr;
  const NamedPolygons* obstacles = nullptr;   // same-layer scenery
  std::vector<TimedConfiguration> frames;     // the trajectory's frames (times strictly increasing)
  std::vector<int> facings;                   // per frame
  std::vector<KeyFrame> keys;                 // each with its stance
  std::vector<AvoidedActor> avoided;          // planned before this actor
  LegMotionSettings settings;
  double margin = 0.01;  // m: the clearance the retiming keeps from the others (the legs are rebuilt after it)
  int rounds = 6;        // retimings at most, each forbidding where rebuilt legs still touched
};

enum class AvoidanceOutcome { kClear, kBlocked };

struct AvoidanceResult {
  AvoidanceOutcome outcome = AvoidanceOutcome::kClear;
  LegMotion motion;          // the retimed frames with their legs
  std::vector<int> facings;  // per frame of motion
  long framesRetimed = 0;    // frames not at their original path position
  int rounds = 0;            // retimings run
  double meetTime = 0;       // when blocked: the first moment its own timing would touch (or come too near)
  double blockedTime = 0;    // ... and the first moment no timing keeps clear
  std::string blockedBy;     // ... and the actor in the way
};

// Retimes the frames clear of the avoided actors and rebuilds the legs. A conflict the
// retiming cannot solve is outcome kBlocked (not an error: the stage words it with the scene's
// locations); a failure of the leg motion itself is an error.
StatusOr<AvoidanceResult> legMotionAvoiding(const AvoidanceRequest& request);

// The configuration at fractional frame position `position` of `frames` (linear between the
// frames around it) and the facing of the nearer frame.
Configuration configurationAtPosition(const std::vector<TimedConfiguration>& frames, const std::vector<int>& facings,
                                      double position, int* facing);

}  // namespace sp
