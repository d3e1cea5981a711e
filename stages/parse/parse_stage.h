// The parse stage: scene + puppets -> scene.json (the normalised model) and sourcemap.json
// (where each key frame was written, kept apart so that moving lines reruns nothing).
#pragma once

#include <memory>

#include "pipeline/scene_model.h"
#include "pipeline/stage.h"

namespace sp {

inline constexpr const char* kSceneJson = "scene.json";
inline constexpr const char* kSourceMapJson = "sourcemap.json";

std::unique_ptr<Stage> makeParseStage();

// Reads the parse stage's output (for later stages).
StatusOr<Scene> loadParsedScene(StageContext& ctx);

}  // namespace sp
