// The parse stage: scene + puppets -> scene.json (the normalised model) and sourcemap.json
// (where each key frame was written, kept apart so that moving lines reruns nothing).
#pragma once

#include <memory>

#include "pipeline/stage.h"
#include "stages/stage_runs.h"

namespace sp {

std::unique_ptr<Stage> makeParseStage(StageRunsSource runs = linkedStageRuns);

// The stage's run() (parse_run.cpp): parses the scene file and its puppets, writes scene.json
// and sourcemap.json.
Status runParseStage(StageContext& ctx);

}  // namespace sp
