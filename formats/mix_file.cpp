#include "formats/mix_file.h"

#include <nlohmann/json.hpp>

namespace sp {

StatusOr<std::optional<MixSummary>> mixSummaryFromJson(const std::string& text) {
  auto mix = nlohmann::json::parse(text, nullptr, false);
  if (mix.is_discarded() || !mix.is_object()) return Status::failed(std::string(kMixJson) + " is not valid JSON");
  if (!mix.contains("waveform") || !mix["waveform"].is_array()) return std::optional<MixSummary>();
  MixSummary sound;
  sound.seconds = mix.value("seconds", 0.0);
  for (auto& v : mix["waveform"])
    if (v.is_number()) sound.peaks.push_back(v.get<double>());
  sound.peakDbfs = mix.value("peak_dbfs", -200.0);
  sound.peakBeforeLimiterDbfs = mix.value("peak_before_limiter_dbfs", -200.0);
  const nlohmann::json clips = mix.value("clips", nlohmann::json::array());
  sound.clips = static_cast<int>(clips.size());
  return std::optional<MixSummary>(sound);
}

}  // namespace sp
