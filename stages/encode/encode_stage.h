// The encode stage: the rendered frames -> <scene>.mp4 (H.264) and a small preview.mp4 (480 px wide).
#pragma once

#include <memory>

#include "pipeline/stage.h"

namespace sp {

std::unique_ptr<Stage> makeEncodeStage();

}  // namespace sp
