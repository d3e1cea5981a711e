// The mix stage: scene.json's audio clips and the film's length (frames.json) -> mix.wav, the
// film's soundtrack (48 kHz stereo, 32-bit float), and mix.json (levels, clips, waveform).
#pragma once

#include <memory>

#include "pipeline/stage.h"
#include "stages/stage_runs.h"

namespace sp {

std::unique_ptr<Stage> makeMixStage(StageRunsSource runs = linkedStageRuns);

// The stage's run() (mix_run.cpp): decodes, places and mixes the clips, writes mix.wav and mix.json.
Status runMixStage(StageContext& ctx);

// The film's length from the render stage's index: frames and fps.
struct FilmLength {
  long frames = 0;
  double fps = 0;
  double seconds() const { return fps > 0 ? frames / fps : 0; }
};

// The length of the film the render stage made (its frames.json), which the mix must last.
StatusOr<FilmLength> mixFilmLength(StageContext& ctx);

}  // namespace sp
