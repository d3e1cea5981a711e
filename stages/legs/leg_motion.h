// The lower body rebuilt (paper section 5): the planner's leg angles are discarded, each leg
// segment swings as a damped pendulum driven by its pivot, and a leg that swings into a
// same-layer obstacle stops where it touches it (an inelastic contact) or, where the body
// carried it in, is moved to the nearest free grid pose by a breadth-first search.
#pragma once

#include <functional>

#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "motion/timed_path.h"
#include "pipeline/scene_model.h"
#include "stages/legs/ground_stance.h"
#include "stages/legs/leg_pendulum.h"
#include "stages/legs/leg_search.h"
#include "stages/legs/swing_fairing.h"
#include "stages/legs/walk_metrics.h"

namespace sp {

struct LegMotionSettings {
  double internalStep = 1e-3;  // s: the pendulum's integration step, independent of the fps
  int contactEvery = 10;       // internal steps between collision corrections (10 ms)
  LegSearchSettings search;
  bool highRiserSteps = true;          // up a high riser (isHighRiser) a step lands clear of its edge or up on its tread, and lifts the whole foot over the edge; off: as legs-17
  bool riserHop = true;                // ... and the body rises as that foot goes over the edge, as far as its leg's limits need (raiseOverRiser); off: as legs-20
  double riserHopRamp = 0.3;           // s: the rise's longest run up to where the foot comes over the edge
  double riserHopSettle = 0.1;         // s: the radius of the smoothing from the raised height onto the tread's stance
  bool stopAtContact = true;           // a leg swinging into an obstacle from a free pose stops where it touches; off: searched out (the paper's BFS alone)
  Eigen::Vector2d gravity = kGravity;
  bool footContact = true;             // feet plant on the same-layer surface (issue 13); off: free pendulums
  double softZone = 12 * M_PI / 180;   // rad: a joint limit pushes back over this last part of the range
  double softStiffness = 400;          // 1/s^2 per rad: the push of a soft limit (critically damped)
  double keyBlend = 0.4;               // s: a key frame's leg angles are reached over this time around it
  int swingSmoothing = 3;              // passes of the [1 4 6 4 1] / 16 smoothing of a lifted leg's angles
  double swingSmoothingTap = 0.04;     // s between the smoothing's taps
  SwingFairingSettings fairing;        // then each swing faired between its planted frames (pull 0: not)
  GroundStanceSettings stance;
  double turnEase = 0.4;               // s: at a turn the stance (easeStanceAcrossTurns) and the planted feet's holds ease over this (0: at once)
  // When set and it answers true, the computation stops as interrupted (Ctrl-C); not part of
  // what the legs are, so not in the stage's key.
  std::function<bool()> stop;
};

struct LegMotionStats {
  long frames = 0;
  long framesCorrected = 0;     // output frames whose legs the correction moved since the last frame
  long searches = 0;            // leg searches run (one per colliding leg at a tick or frame)
  long searchesFound = 0;       // ... that found a free pose
  double meanBfsDepth = 0;      // over the searches that found one, grid steps
  int maxBfsDepth = 0;
  long collisionChecks = 0;     // leg poses tested by the searches
  long posesProven = 0;         // leg poses the searches knew to collide from the leg's last search (untested)
  std::vector<long> framesWithoutFreePose;  // output frames where a search gave up (planner legs kept)
  long framesWithLegContact = 0;  // output frames whose final legs still touch an obstacle (should be 0)
  long framesSmoothed = 0;        // leg-frames the swing smoothing or the swing fairing changed (collision-free)
  // Per frame, the legs (legsOfPuppet's order: bit 0 the first, bit 1 the second) whose foot the
  // contact model holds planted on the surface there (static friction: it may not move).
  std::vector<int> plantedFeet;
  long footfalls = 0;             // times a swinging foot landed on the surface
  long liftoffs = 0;              // times a planted foot left it
  GroundStanceStats stance;
};

struct LegMotion {
  std::vector<TimedConfiguration> frames;  // the input frames with joints 7-10 rebuilt
  LegMotionStats stats;
  WalkMetrics walk;  // the walking figures of the frames (filled by the legs stage)
};

// Rebuilds the legs of every frame of `trajectory` (times strictly increasing) for `puppet`
// among `obstacles`: the pelvis grounded (only y changes), feet that plant and lift, pendulum
// swings between, the key frames' leg angles (`keys`) at their times. Each frame faces as
// `facings` says (1 or -1, empty: all 1): the legs are simulated in the puppet's own frame,
// which the flip at a turn leaves continuous (a planted foot stays planted, mirrored with the
// body). Deterministic.
StatusOr<LegMotion> computeLegMotion(const Puppet& puppet, const NamedPolygons& obstacles,
                                     const std::vector<TimedConfiguration>& trajectory,
                                     const LegMotionSettings& settings = {}, const std::vector<KeyFrame>& keys = {},
                                     const std::vector<int>& facings = {});

// The stats and the walking figures as motion.json records them.
nlohmann::json legMotionStatsJson(const LegMotionStats& stats);
nlohmann::json walkMetricsJson(const WalkMetrics& metrics);

}  // namespace sp
