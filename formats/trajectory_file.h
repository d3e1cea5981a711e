// The secondary stage's output, trajectory.json: the timed per-frame upper-body motion of the
// scene's actors, one file each (format in docs/trajectory-format.md). The legs stage reads them.
#pragma once

#include <string>
#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

inline constexpr const char* kTrajectoryFile = "trajectory.json";
inline constexpr const char* kTrajectoryFormat = "shadowplay-trajectory/1";

// The trajectory file of the actor at `actorIndex` in the scene: trajectory.json for the first,
// trajectory-<name>.json for the others.
std::string trajectoryFilePath(int actorIndex, const std::string& actorName);

// One output frame.
struct TrajectoryFrame {
  double t = 0;                    // s
  Configuration q{};               // x, y, theta, j2..j10; m and rad
  std::vector<std::string> swing;  // per pattern group: "forward" | "back"
  bool followed = true;            // every arm at its swung pose (none yielded) on this frame
  int facing = 1;                  // 1 facing +x, -1 facing -x (the puppet mirrored about its pelvis)
};

// Before/after figures of the stage.
struct TrajectoryStats {
  double pathLengthBefore = 0, pathLengthAfter = 0;  // pelvis track, m
  double pelvisJerkBefore = 0, pelvisJerkAfter = 0;  // RMS of the pelvis's jerk, m/s^3
  double swingFollowedShare = 1;                     // frames followed / frames
  std::vector<std::string> smoothing;                // per phase: the smoothing accepted
};

struct Trajectory {
  std::string actor;
  double fps = 0;
  std::vector<std::string> groups;  // pattern group names, the order of `swing`
  std::vector<TrajectoryFrame> frames;
  TrajectoryStats stats;
};

// Canonical JSON text (one frame per line; same trajectory, same bytes).
std::string trajectoryToJson(const Trajectory& trajectory);
// Reads the text trajectoryToJson wrote; an error names what is wrong.
StatusOr<Trajectory> trajectoryFromJson(const std::string& text);

}  // namespace sp
