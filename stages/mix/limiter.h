// A look-ahead peak limiter: keeps every sample of a mix under a ceiling by turning the gain
// down smoothly before a loud passage and back up after it, instead of clipping the peaks.
#pragma once

#include <vector>

namespace sp {

// How the limiter moves its gain.
struct LimiterSettings {
  float ceiling = 0.891f;   // linear peak ceiling (-1 dBFS)
  int lookahead = 240;      // samples per channel the gain starts falling before a peak (5 ms at 48 kHz)
  double release = 0.1;     // s for the gain to recover most of the way (time constant)
  int rate = 48000;         // samples per second, for `release`
};

// What the limiter did.
struct LimiterResult {
  float minGain = 1;        // the lowest gain applied (1 = the mix was left as it was)
  long limitedFrames = 0;   // frames whose gain was below 1
};

// Limits the interleaved `samples` (`channels` per frame) in place. The gain is linked across
// channels (the stereo image stays put) and its every step spans the look-ahead, so it never
// changes abruptly; afterwards no sample's magnitude exceeds the ceiling.
LimiterResult limitPeaks(std::vector<float>& samples, int channels, const LimiterSettings& settings = {});

}  // namespace sp
