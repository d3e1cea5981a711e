// motion.json: the final per-frame motion of one actor (see docs/motion-format.md), with the
// world outlines of its parts and of its same-layer obstacles, so that any tool can check
// contact without our code. Written by the legs stage, read by render and the report.
// Deterministic: the same motion gives the same bytes.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "motion/timed_path.h"
#include "pipeline/scene_model.h"

namespace sp {

inline constexpr const char* kMotionJson = "motion.json";
inline constexpr const char* kMotionFormat = "shadowplay-motion/1";

// Canonical JSON text of an actor's `frames` at `fps`, its obstacles being the scene's objects
// on the actor's layer; `stats` (the legs stage's figures) and `walk` (the walking figures,
// numbers by name) are objects, written as given. `facings` gives each frame's facing (1 or -1;
// empty: all 1); a frame's part outlines are those of the puppet facing that way. `dangling`
// gives each frame's dangling-part angles by name (empty: the puppet has none); a frame then
// holds them as `dangling`, and `parts` holds the props' and dangling parts' outlines too.
std::string motionFileJson(const Scene& scene, const Actor& actor, double fps,
                           const std::vector<TimedConfiguration>& frames, const nlohmann::json& stats,
                           const nlohmann::json& walk, const std::vector<int>& facings = {},
                           const std::vector<std::map<std::string, double>>& dangling = {});

// What a reader of motion.json gets back (the outlines are left to the file).
struct MotionFile {
  std::string actor;
  double fps = 0;
  std::vector<TimedConfiguration> frames;
  std::vector<int> facings;            // per frame: 1 facing +x, -1 facing -x (mirrored)
  std::map<std::string, double> walk;  // the walking figures, by name
  std::vector<std::map<std::string, double>> dangling;  // per frame: dangling parts' angles by name (rad)
};

// Reads the frames back from motion.json text.
StatusOr<MotionFile> motionFileFromJson(const std::string& text);

}  // namespace sp
