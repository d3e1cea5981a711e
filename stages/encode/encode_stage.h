// The encode stage: the rendered frames -> <scene>.mp4 (H.264) and a small preview.mp4 (480 px wide).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/scene_model.h"
#include "pipeline/stage.h"
#include "stages/stage_runs.h"

namespace sp {

std::unique_ptr<Stage> makeEncodeStage(StageRunsSource runs = linkedStageRuns);

// The stage's run() (encode_run.cpp): writes the film, the preview and the captions, encode.json.
Status runEncodeStage(StageContext& ctx);

// What the build writes: --format, else the scene's video.format (mp4 | png).
std::string encodeFormat(const StageContext& ctx, const Scene& scene);
// A caption file beside the film, for `track` and `burn` (a player can still show it).
bool encodeWritesVtt(const Scene& scene);
// A stage's recorded outputs (name -> hash) whose names start with `prefix`, from its stamp.
StatusOr<nlohmann::json> recordedStageOutputs(StageContext& ctx, const std::string& stage, const std::string& prefix);

}  // namespace sp
