// Dangling parts (issue 14): a tassel, a beard, a plume, a ribbon hanging from a joint's part and
// swinging as the paper's pendulums (section 5.1), driven by the motion of the point it hangs
// from; soft limits turn a swing back before its hard stop, and a part that would enter a
// same-layer obstacle is moved to the free angle nearest its swing (a 1-D search, as the legs').
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "motion/timed_path.h"
#include "pipeline/scene_model.h"
#include "stages/legs/leg_pendulum.h"
#include "stages/legs/leg_search.h"

namespace sp {

struct DanglingSettings {
  double internalStep = 1e-3;           // s: the pendulums' integration step, independent of the fps
  int contactEvery = 10;                // internal steps between collision corrections (10 ms)
  double gridStep = 0.5 * M_PI / 180;   // rad between the angles a search tries
  int maxDepth = 360;                   // grid steps searched either way before giving up
  Eigen::Vector2d gravity = kGravity;
  double softZone = 12 * M_PI / 180;    // rad: a limit pushes back over this last part of the range
  double softStiffness = 400;           // 1/s^2 per rad: the push of a soft limit (critically damped)
};

struct DanglingStats {
  long searches = 0;        // searches run (one per touching part per tick or frame)
  long searchesFound = 0;   // ... that found a free angle
  long collisionChecks = 0; // angles the searches tested
  long framesWithContact = 0;  // output frames where a dangling part still touches an obstacle
};

struct DanglingMotion {
  // Per output frame, the angle of each of the puppet's dangling parts (Puppet::dangling order),
  // rad, in the frame of the joint that carries it (0: hanging along that frame's -y).
  std::vector<std::vector<double>> angles;
  DanglingStats stats;
};

// Simulates the puppet's dangling parts along `frames` (the final motion: times strictly
// increasing, facing per `facings`, empty: all 1) among the same-layer `obstacles`. In the
// puppet's own frame (as the legs: a flip at a turn is no jolt). Deterministic.
StatusOr<DanglingMotion> computeDanglingMotion(const Puppet& puppet, const NamedPolygons& obstacles,
                                               const std::vector<TimedConfiguration>& frames,
                                               const std::vector<int>& facings = {},
                                               const DanglingSettings& settings = {});

// The world outline of dangling part `index` of the puppet at q, facing `facing`, at `angle`.
Polygon danglingOutline(const Puppet& puppet, size_t index, const Configuration& q, int facing, double angle);

// The per-frame angles by part name, as motion.json's `frames[i].dangling` holds them.
std::vector<std::map<std::string, double>> danglingByName(const Puppet& puppet, const DanglingMotion& motion);
// The stats as motion.json's `stats.dangling` records them.
nlohmann::json danglingStatsJson(const DanglingStats& stats);

}  // namespace sp
