#include "stages/mix/mixer.h"

#include <samplerate.h>

#include <algorithm>
#include <cmath>

namespace sp {

StatusOr<DecodedAudio> toMixFormat(const DecodedAudio& clip) {
  if (clip.channels <= 0 || clip.rate <= 0) return Status::failed("a clip has no channels or no sample rate");
  DecodedAudio stereo;
  stereo.rate = clip.rate;
  stereo.channels = kMixChannels;
  stereo.format = clip.format;
  const long frames = clip.frames();
  stereo.samples.resize(static_cast<size_t>(frames) * kMixChannels);
  for (long f = 0; f < frames; ++f) {
    const float* in = &clip.samples[static_cast<size_t>(f * clip.channels)];
    stereo.samples[static_cast<size_t>(2 * f)] = in[0];
    stereo.samples[static_cast<size_t>(2 * f + 1)] = clip.channels > 1 ? in[1] : in[0];
  }
  if (clip.rate == kMixRate) return stereo;
  DecodedAudio out;
  out.rate = kMixRate;
  out.channels = kMixChannels;
  out.format = clip.format;
  const double ratio = static_cast<double>(kMixRate) / clip.rate;
  out.samples.resize(static_cast<size_t>(std::ceil(frames * ratio) + 16) * kMixChannels);
  SRC_DATA data{};
  data.data_in = stereo.samples.data();
  data.input_frames = frames;
  data.data_out = out.samples.data();
  data.output_frames = static_cast<long>(out.samples.size() / kMixChannels);
  data.src_ratio = ratio;
  int error = src_simple(&data, SRC_SINC_MEDIUM_QUALITY, kMixChannels);
  if (error) return Status::failed(std::string("resampling failed: ") + src_strerror(error));
  out.samples.resize(static_cast<size_t>(data.output_frames_gen) * kMixChannels);
  return out;
}

StatusOr<MixResult> mixClips(const std::vector<PlacedClip>& clips, double filmSeconds, double endFade,
                             const LimiterSettings& limiter) {
  MixResult result;
  const long filmFrames = std::max(0L, std::lround(filmSeconds * kMixRate));
  result.audio.rate = kMixRate;
  result.audio.channels = kMixChannels;
  result.audio.format = "WAV/Float";
  std::vector<float>& mix = result.audio.samples;
  mix.assign(static_cast<size_t>(filmFrames) * kMixChannels, 0.0f);
  for (auto& clip : clips) {
    auto converted = toMixFormat(clip.audio);
    if (!converted.isOk()) return converted.status();
    const long frames = converted->frames();
    const long offset = std::lround(clip.start * kMixRate);
    const double gain = std::pow(10.0, clip.gainDb / 20.0);
    const double fadeIn = clip.fadeIn * kMixRate, fadeOut = clip.fadeOut * kMixRate;
    if (offset + frames > filmFrames) result.fadedAtEnd = true;
    for (long f = 0; f < frames && offset + f < filmFrames; ++f) {
      double g = gain;
      if (fadeIn > 0 && f < fadeIn) g *= f / fadeIn;
      const double left = static_cast<double>(frames - 1 - f);
      if (fadeOut > 0 && left < fadeOut) g *= left / fadeOut;
      for (int c = 0; c < kMixChannels; ++c)
        mix[static_cast<size_t>((offset + f) * kMixChannels + c)] +=
            static_cast<float>(g * converted->samples[static_cast<size_t>(f * kMixChannels + c)]);
    }
  }
  if (result.fadedAtEnd && filmFrames > 0) {
    const long fade = std::min(std::lround(endFade * kMixRate), filmFrames / 4);
    for (long i = 0; i < fade; ++i) {
      const long f = filmFrames - fade + i;
      const float g = static_cast<float>(fade - 1 - i) / static_cast<float>(std::max(1L, fade - 1));
      for (int c = 0; c < kMixChannels; ++c) mix[static_cast<size_t>(f * kMixChannels + c)] *= g;
    }
  }
  for (float s : mix) result.peakBeforeLimiter = std::max(result.peakBeforeLimiter, std::fabs(s));
  LimiterSettings settings = limiter;
  settings.rate = kMixRate;
  result.limiter = limitPeaks(mix, kMixChannels, settings);
  for (float s : mix) result.peak = std::max(result.peak, std::fabs(s));
  return result;
}

}  // namespace sp
