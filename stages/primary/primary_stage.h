// The primary stage: plans each actor's motion phase by phase (key frame to key frame) and
// writes primary/phase-NN.json per phase; phases are cached one by one.
#pragma once

#include <memory>

#include "pipeline/stage.h"

namespace sp {

inline constexpr const char* kPrimaryCodeVersion = "primary-5";

std::unique_ptr<Stage> makePrimaryStage();

}  // namespace sp
