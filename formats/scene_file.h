// The parse stage's files: scene.json (the normalised model, pipeline/scene_model.h's JSON form)
// and sourcemap.json (where each key frame was written, kept apart so that moving lines in the
// scene file reruns nothing). Written by parse, read by every later stage.
#pragma once

#include <string>

#include "pipeline/scene_model.h"
#include "pipeline/stage.h"

namespace sp {

inline constexpr const char* kSceneJson = "scene.json";
inline constexpr const char* kSourceMapJson = "sourcemap.json";

// Canonical text of sourcemap.json for `scene` (each actor's key frame locations).
std::string sourceMapJson(const Scene& scene);

// Reads scene.json and, where present, the key frame locations of sourcemap.json.
StatusOr<Scene> loadParsedScene(StageContext& ctx);

}  // namespace sp
