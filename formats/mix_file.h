// The mix stage's files: mix.wav (the film's soundtrack, 48 kHz stereo, 32-bit float) and
// mix.json (levels, clips, waveform). Written by mix; mix.wav is read by encode, mix.json by
// the report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pipeline/status.h"

namespace sp {

inline constexpr const char* kMixWav = "mix.wav";
inline constexpr const char* kMixJson = "mix.json";
// Number of points of the waveform in mix.json.
inline constexpr int kWaveformPoints = 600;

// What mix.json says of the soundtrack.
struct MixSummary {
  double seconds = 0;          // the film's length the mix was made for
  std::vector<double> peaks;   // the waveform: largest magnitude per equal slice of `seconds`
  double peakDbfs = -200;      // after the limiter
  double peakBeforeLimiterDbfs = -200;
  int clips = 0;
};

// Reads mix.json; nullopt for a silent film's (no waveform).
StatusOr<std::optional<MixSummary>> mixSummaryFromJson(const std::string& text);

}  // namespace sp
