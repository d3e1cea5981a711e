// The build graph: every stage shadowplay has, in run order.
#pragma once

#include <string>
#include <vector>

#include "pipeline/stage_engine.h"
#include "stages/stage_runs.h"

namespace sp {

// Every stage name of the full pipeline, in order (some may not be built yet).
const std::vector<std::string>& pipelineStageNames();

// Adds the stages that exist to the engine; their run() comes from `runs` (the shadowplay command
// passes loadedStageRuns, so that only a build with work to do loads what the stages link).
Status registerStages(StageEngine& engine, StageRunsSource runs = linkedStageRuns);

}  // namespace sp
