// The secondary stage: the primary plan's phases of the scene's first actor become the timed,
// smoothed per-frame upper-body trajectory, trajectory.json (docs/trajectory-format.md).
#pragma once

#include <memory>

#include "pipeline/stage.h"

namespace sp {

inline constexpr const char* kSecondaryCodeVersion = "secondary-5";  // 4: frames retimed locally where the motion between them cuts the path's corners; the swing checks the whole pose's motion; 5: timing.easing walk (the default): a walking phase at a steady pace with short ramps

std::unique_ptr<Stage> makeSecondaryStage();

}  // namespace sp
