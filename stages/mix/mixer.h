// The soundtrack's mix: every clip made 48 kHz stereo (libsamplerate), placed at its start,
// given its gain and fades, summed, cut or padded to the film's length, and kept under full
// scale by the limiter.
#pragma once

#include <vector>

#include "formats/audio_file.h"
#include "stages/mix/limiter.h"

namespace sp {

inline constexpr int kMixRate = 48000;
inline constexpr int kMixChannels = 2;

// A decoded clip and where and how it plays.
struct PlacedClip {
  DecodedAudio audio;
  double start = 0;    // s
  double gainDb = 0;   // dB
  double fadeIn = 0;   // s
  double fadeOut = 0;  // s
};

// The mix and what happened on the way.
struct MixResult {
  DecodedAudio audio;           // kMixRate, kMixChannels, exactly the film's length
  float peakBeforeLimiter = 0;  // linear
  float peak = 0;               // linear, after the limiter
  LimiterResult limiter;
  bool fadedAtEnd = false;      // some clip ran past the film's end and the mix was faded out
};

// Converts a clip to kMixChannels (mono is copied to both sides, more than two channels keep
// the front pair) at kMixRate.
StatusOr<DecodedAudio> toMixFormat(const DecodedAudio& clip);

// Mixes the clips into `filmSeconds` of sound. When a clip runs past the end the last
// `endFade` seconds (at most a quarter of the film) fade to silence.
StatusOr<MixResult> mixClips(const std::vector<PlacedClip>& clips, double filmSeconds, double endFade = 1.0,
                             const LimiterSettings& limiter = {});

}  // namespace sp
