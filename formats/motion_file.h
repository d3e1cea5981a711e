// motion.json: the final per-frame motion of every actor (see docs/motion-format.md), with the
// world outlines of its parts and of its same-layer obstacles, so that any tool can check
// contact without our code. Written by the legs stage, read by render, the report and serve.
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
inline constexpr const char* kMotionFormat = "shadowplay-motion/2";

// One actor's entry of motion.json (canonical JSON text): its `frames` (each with its facing,
// 1 or -1, from `facings`; empty: all 1, and the world outlines of the parts of the puppet
// facing that way), its obstacles being the scene's objects on its layer; `stats` (the legs
// stage's figures) and `walk` (the walking figures, numbers by name) are written as given.
// `dangling` gives each frame's dangling-part angles by name (empty: the puppet has none); a
// frame then holds them as `dangling`, and `parts` holds the props' and dangling parts' outlines too.
std::string motionActorJson(const Scene& scene, const Actor& actor, const std::vector<TimedConfiguration>& frames,
                            const nlohmann::json& stats, const nlohmann::json& walk,
                            const std::vector<int>& facings = {},
                            const std::vector<std::map<std::string, double>>& dangling = {});

// motion.json's text: `fps` and the actors' entries (motionActorJson's texts, in scene order).
std::string motionFileJson(double fps, const std::vector<std::string>& actorEntries);

// What a reader gets back of one actor (the outlines are left to the file).
struct MotionActor {
  std::string actor;
  std::string layer;
  std::vector<TimedConfiguration> frames;
  std::vector<int> facings;            // per frame: 1 facing +x, -1 facing -x (mirrored)
  std::map<std::string, double> walk;  // the walking figures, by name
  std::vector<std::map<std::string, double>> dangling;  // per frame: dangling parts' angles by name (rad)

  // The dangling angles at time t (those of the nearer frame; empty when it has none).
  std::map<std::string, double> danglingAt(double t) const;
  // The pose at time t: linear between the frames around t, the first frame before them and
  // the last after them; `facing` (if given) gets the facing of the nearer frame.
  Configuration poseAt(double t, int* facing = nullptr) const;
};

struct MotionFile {
  double fps = 0;
  std::vector<MotionActor> actors;  // in scene order

  // The actor named `name`, or nullptr.
  const MotionActor* find(const std::string& name) const;
};

// Reads motion.json text back.
StatusOr<MotionFile> motionFileFromJson(const std::string& text);
// Reads one actor's entry (motionActorJson's text); `what` names it in messages.
StatusOr<MotionActor> motionActorFromJson(const std::string& text, const std::string& what);

}  // namespace sp
