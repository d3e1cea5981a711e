// Captions as a WebVTT file (<scene>.vtt beside the film), which players and browsers load
// next to an MP4.
#pragma once

#include <string>
#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

// "HH:MM:SS.mmm", as WebVTT writes a cue time.
std::string webVttTime(double seconds);
// The WebVTT text of the captions, cut to the film's `seconds` (cues starting after it are left
// out). Text is escaped (&, <, >), so it shows as written.
std::string webVtt(const std::vector<Caption>& captions, double seconds);
// The captions cut to the film's length, as webVtt and the subtitle track hold them.
std::vector<Caption> captionsWithin(const std::vector<Caption>& captions, double seconds);

}  // namespace sp
