// The parse stage: scene + puppets -> scene.json (the normalised model) and sourcemap.json
// (where each key frame was written, kept apart so that moving lines reruns nothing).
#pragma once

#include <memory>

#include "pipeline/stage.h"

namespace sp {

std::unique_ptr<Stage> makeParseStage();

}  // namespace sp
