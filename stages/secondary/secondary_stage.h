// The secondary stage: the primary plan's phases of the scene's first actor become the timed,
// smoothed per-frame upper-body trajectory, trajectory.json (docs/trajectory-format.md).
#pragma once

#include <memory>

#include "pipeline/stage.h"

namespace sp {

inline constexpr const char* kSecondaryCodeVersion = "secondary-3";

std::unique_ptr<Stage> makeSecondaryStage();

}  // namespace sp
