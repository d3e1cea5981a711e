// The primary stage: plans each actor's motion phase by phase (key frame to key frame) and
// writes primary/phase-NN.json per phase; phases are cached one by one.
#pragma once

#include <memory>

#include "pipeline/stage.h"
#include "stages/stage_runs.h"

namespace sp {

inline constexpr const char* kPrimaryCodeVersion = "primary-5";

std::unique_ptr<Stage> makePrimaryStage(StageRunsSource runs = linkedStageRuns);

// The stage's run() (primary_run.cpp): plans every phase of every actor that changed.
Status runPrimaryStage(StageContext& ctx);

}  // namespace sp
