// The parse stage's files: scene.json (the normalised model, pipeline/scene_model.h's JSON form)
// and sourcemap.json (where each key frame was written, kept apart so that moving lines in the
// scene file reruns nothing). Written by parse, read by every later stage.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/scene_model.h"
#include "pipeline/stage.h"

namespace sp {

inline constexpr const char* kSceneJson = "scene.json";
inline constexpr const char* kSourceMapJson = "sourcemap.json";

// Canonical text of sourcemap.json for `scene` (each actor's key frame locations).
std::string sourceMapJson(const Scene& scene);

// Reads scene.json and, where present, the key frame locations of sourcemap.json.
StatusOr<Scene> loadParsedScene(StageContext& ctx);

// scene.json as a JSON value, for a stage's key; not ok (naming `stage`) when it is unreadable
// or has no actor.
StatusOr<nlohmann::json> readSceneJsonValue(StageContext& ctx, const std::string& stage);

// The key parts of a stage with a unit per actor: each actor's parts (`actorParts(a)`), named
// with the actor's name in front (the first actor's bare), so that --explain names who changed.
StatusOr<KeyParts> perActorKeyParts(const nlohmann::json& scene,
                                    const std::function<StatusOr<KeyParts>(size_t)>& actorParts);

}  // namespace sp
