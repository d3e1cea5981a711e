#include "stages/mix/mix_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "formats/frames_file.h"
#include "formats/mix_file.h"
#include "formats/scene_file.h"
#include "pipeline/hash.h"
#include "pipeline/scene_model.h"
#include "stages/mix/mixer.h"

namespace sp {

namespace {

using nlohmann::json;

double decibels(double linear) { return linear > 0 ? std::round(200.0 * std::log10(linear)) / 10.0 : -200.0; }

// Per point of the waveform, the largest magnitude over both channels.
json waveform(const DecodedAudio& audio) {
  json peaks = json::array();
  const long frames = audio.frames();
  if (frames == 0) return peaks;
  for (int i = 0; i < kWaveformPoints; ++i) {
    long from = frames * i / kWaveformPoints, to = std::max(from + 1, frames * (i + 1) / kWaveformPoints);
    float peak = 0;
    for (long f = from; f < to && f < frames; ++f)
      for (int c = 0; c < audio.channels; ++c)
        peak = std::max(peak, std::fabs(audio.samples[static_cast<size_t>(f * audio.channels + c)]));
    peaks.push_back(std::round(peak * 1e4) / 1e4);
  }
  return peaks;
}

}  // namespace

Status runMixStage(StageContext& ctx) {
  auto scene = loadParsedScene(ctx);
  if (!scene.isOk()) return scene.status();
  auto length = mixFilmLength(ctx);
  if (!length.isOk()) return length.status();
  json report = {{"format", "shadowplay-mix/1"}, {"rate", kMixRate}, {"channels", kMixChannels},
                 {"seconds", length->seconds()}};
  if (scene->audio.empty()) {
    report["file"] = nullptr;
    report["clips"] = json::array();
    SP_RETURN_IF_ERROR(ctx.fs.removeFile(ctx.outPath(kMixWav)));
    ctx.notes.push_back("no audio clips: the film is silent");
    return ctx.fs.writeFileAtomic(ctx.outPath(kMixJson), report.dump(1) + "\n");
  }
  std::vector<PlacedClip> clips;
  json clipReport = json::array();
  for (auto& clip : scene->audio) {
    auto bytes = ctx.fs.readFile(clip.file);
    if (!bytes.isOk()) return Status::failed("mix: cannot read the audio file " + clip.file);
    if (sha256Hex(*bytes) != clip.fileHash)
      return Status::failed("mix: " + clip.file + " changed after parse read it; build again");
    ctx.discoveredInputs.push_back(clip.file);
    auto decoded = decodeAudio(*bytes);
    if (!decoded.isOk()) return Status::failed("mix: " + clip.file + ": " + decoded.status().message());
    clipReport.push_back({{"file", clip.file}, {"format", decoded->format}, {"rate", decoded->rate},
                          {"channels", decoded->channels},
                          {"seconds", static_cast<double>(decoded->frames()) / decoded->rate},
                          {"start", clip.start}, {"gain", clip.gain}});
    clips.push_back({std::move(*decoded), clip.start, clip.gain, clip.fadeIn, clip.fadeOut});
  }
  auto mix = mixClips(clips, length->seconds());
  if (!mix.isOk()) return mix.status();
  auto wav = encodeWavFloat(mix->audio);
  if (!wav.isOk()) return wav.status();
  report["file"] = kMixWav;
  report["frames"] = mix->audio.frames();
  report["clips"] = clipReport;
  report["peak_dbfs"] = decibels(mix->peak);
  report["peak_before_limiter_dbfs"] = decibels(mix->peakBeforeLimiter);
  report["limiter_min_gain_db"] = decibels(mix->limiter.minGain);
  report["limited_frames"] = mix->limiter.limitedFrames;
  report["faded_at_end"] = mix->fadedAtEnd;
  report["waveform"] = waveform(mix->audio);
  SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kMixWav), *wav));
  char note[160];
  std::snprintf(note, sizeof note, "mixed %zu clips into %.2f s, peak %.1f dBFS%s", clips.size(), length->seconds(),
                decibels(mix->peak), mix->limiter.limitedFrames ? " (limited)" : "");
  ctx.notes.push_back(note);
  return ctx.fs.writeFileAtomic(ctx.outPath(kMixJson), report.dump(1) + "\n");
}

}  // namespace sp
