// The secondary stage: the primary plan's phases of the scene's first actor become the timed,
// smoothed per-frame upper-body trajectory, trajectory.json (docs/trajectory-format.md).
#pragma once

#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>

#include "pipeline/stage.h"
#include "stages/stage_runs.h"

namespace sp {

inline constexpr const char* kSecondaryCodeVersion = "secondary-5";  // 4: frames retimed locally where the motion between them cuts the path's corners; the swing checks the whole pose's motion; 5: timing.easing walk (the default): a walking phase at a steady pace with short ramps

std::unique_ptr<Stage> makeSecondaryStage(StageRunsSource runs = linkedStageRuns);

// The stage's run() (secondary_run.cpp): times and smooths every actor whose inputs changed.
Status runSecondaryStage(StageContext& ctx);

// Everything actor `a`'s trajectory depends on (part of the stage's key and of the actor's unit).
StatusOr<KeyParts> secondaryActorKeyParts(StageContext& ctx, const nlohmann::json& scene, size_t a);

}  // namespace sp
