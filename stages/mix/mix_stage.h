// The mix stage: scene.json's audio clips and the film's length (frames.json) -> mix.wav, the
// film's soundtrack (48 kHz stereo, 32-bit float), and mix.json (levels, clips, waveform).
#pragma once

#include <memory>

#include "pipeline/stage.h"

namespace sp {

std::unique_ptr<Stage> makeMixStage();

}  // namespace sp
