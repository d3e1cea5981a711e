// The build graph: every stage shadowplay has, in run order.
#pragma once

#include <string>
#include <vector>

#include "pipeline/stage_engine.h"

namespace sp {

// Every stage name of the full pipeline, in order (some may not be built yet).
const std::vector<std::string>& pipelineStageNames();

// Adds the stages that exist to the engine.
Status registerStages(StageEngine& engine);

}  // namespace sp
