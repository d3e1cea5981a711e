#include "stages/mix/limiter.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace sp {

LimiterResult limitPeaks(std::vector<float>& samples, int channels, const LimiterSettings& settings) {
  LimiterResult result;
  if (channels <= 0 || samples.empty()) return result;
  const long frames = static_cast<long>(samples.size()) / channels;
  const long window = std::max(1, settings.lookahead);
  // The gain each frame needs on its own to stay under the ceiling.
  std::vector<double> need(static_cast<size_t>(frames), 1.0);
  bool any = false;
  for (long f = 0; f < frames; ++f) {
    float peak = 0;
    for (int c = 0; c < channels; ++c) peak = std::max(peak, std::fabs(samples[static_cast<size_t>(f * channels + c)]));
    if (peak > settings.ceiling) {
      need[static_cast<size_t>(f)] = settings.ceiling / peak;
      any = true;
    }
  }
  if (!any) return result;
  // Look ahead: the lowest need over the next `window` frames (a sliding minimum), then a
  // release that lets the gain rise back towards 1 exponentially, never above what is needed.
  std::vector<double> held(static_cast<size_t>(frames));
  std::deque<long> minima;  // indices with increasing need
  for (long f = frames - 1; f >= 0; --f) {
    while (!minima.empty() && need[static_cast<size_t>(minima.back())] >= need[static_cast<size_t>(f)]) minima.pop_back();
    minima.push_back(f);
    while (minima.front() >= f + window) minima.pop_front();
    held[static_cast<size_t>(f)] = need[static_cast<size_t>(minima.front())];
  }
  const double recover = 1.0 - std::exp(-1.0 / (settings.release * settings.rate));
  double gain = 1.0;
  for (long f = 0; f < frames; ++f) {
    gain = std::min(held[static_cast<size_t>(f)], gain + (1.0 - gain) * recover);
    held[static_cast<size_t>(f)] = gain;
  }
  // Smooth with a moving average over the window: each averaged frame only sees gains held for
  // a peak ahead of it, so the gain at the peak is still at most what the peak needs.
  // Before the first frame the gain is taken as the first frame's, which keeps that bound for
  // peaks in the first window.
  double sum = 0;
  const double before = held.front();
  for (long f = 0; f < frames; ++f) {
    sum += held[static_cast<size_t>(f)];
    if (f >= window) sum -= held[static_cast<size_t>(f - window)];
    long count = std::min(f + 1, window);
    double g = (sum + before * static_cast<double>(window - count)) / static_cast<double>(window);
    g = std::min(g, 1.0);
    if (g < 1.0 - 1e-12) ++result.limitedFrames;
    result.minGain = std::min(result.minGain, static_cast<float>(g));
    for (int c = 0; c < channels; ++c) {
      float& s = samples[static_cast<size_t>(f * channels + c)];
      s = static_cast<float>(s * g);
      // Rounding to float can leave a peak a hair over; the bound is the contract.
      s = std::clamp(s, -settings.ceiling, settings.ceiling);
    }
  }
  return result;
}

}  // namespace sp
