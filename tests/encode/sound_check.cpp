// sound_check: checks a built film's sound and captions from the outside (ffprobe and FFmpeg,
// not our code), and prints the figures:
//   - the film and the preview hold an AAC-LC, 48 kHz, stereo track whose duration is the
//     video's to within one frame;
//   - the film's sound decoded by FFmpeg, aligned, correlates >= 0.99 with the mix stage's
//     mix.wav, at a lag of one AAC priming frame (1024 samples, 21.3 ms: mp4mux writes no edit
//     list to hide the encoder's priming, so the sound plays that much behind the picture);
//   - with video.captions: track the MP4 holds a mov_text track whose cues FFmpeg reads back;
//   - the .vtt parses (FFmpeg's WebVTT demuxer) and holds every caption of scene.json.
//
//   sound_check out/bridge
// Exit 0 when every check passes, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "formats/audio_file.h"
#include "pipeline/file_system.h"
#include "pipeline/scene_model.h"
#include "tests/encode/audio_compare.h"

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if (!ok) ++failures;
}

double number(const std::string& text) {
  try {
    return std::stod(text);
  } catch (...) {
    return -1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sp;
  if (argc != 2) {
    std::fprintf(stderr, "usage: sound_check <out>/<scene>\n");
    return 2;
  }
  const std::string dir = argv[1];
  RealFileSystem fs;
  auto sceneText = fs.readFile(dir + "/scene.json");
  if (!sceneText.isOk()) return std::fprintf(stderr, "no scene.json in %s\n", dir.c_str()), 1;
  auto scene = sceneFromJson(*sceneText);
  if (!scene.isOk()) return std::fprintf(stderr, "%s\n", scene.status().message().c_str()), 1;
  const double frame = 1.0 / scene->screen.fps;

  for (const std::string& name : {scene->name + ".mp4", std::string("preview.mp4")}) {
    const std::string path = dir + "/" + name;
    std::string audio = testing::probeStream(path, "audio"), video = testing::probeStream(path, "video");
    if (!scene->audio.empty()) {
      check(testing::probeValue(audio, "codec_name") == "aac" && testing::probeValue(audio, "profile") == "LC" &&
                testing::probeValue(audio, "sample_rate") == "48000" && testing::probeValue(audio, "channels") == "2",
            name + ": AAC-LC 48 kHz stereo (" + audio + ")");
      double a = number(testing::probeValue(audio, "duration")), v = number(testing::probeValue(video, "duration"));
      char text[160];
      std::snprintf(text, sizeof text, "%s: audio %.4f s, video %.4f s, difference %.1f ms (a frame is %.1f ms)",
                    name.c_str(), a, v, (a - v) * 1000, frame * 1000);
      check(a > 0 && v > 0 && std::fabs(a - v) <= frame, text);
    }
    if (!scene->captions.empty() && scene->video.captions == "track") {
      std::string subtitle = testing::probeStream(path, "subtitle");
      check(testing::probeValue(subtitle, "codec_name") == "mov_text", name + ": a mov_text subtitle track (" + subtitle + ")");
      std::string cues = testing::commandOutput("ffmpeg -v error -i '" + path + "' -map 0:s:0 -f webvtt - 2>&1");
      bool all = true;
      for (auto& c : scene->captions) all = all && cues.find(c.text) != std::string::npos;
      check(all, name + ": FFmpeg reads every caption back from the subtitle track");
    }
  }

  if (!scene->audio.empty()) {
    auto wav = fs.readFile(dir + "/mix.wav");
    auto mix = wav.isOk() ? decodeAudio(*wav) : StatusOr<DecodedAudio>(Status::failed("no mix.wav"));
    check(mix.isOk(), "mix.wav decodes");
    if (mix.isOk()) {
      float peak = 0;
      for (float s : mix->samples) peak = std::max(peak, std::fabs(s));
      char text[160];
      std::snprintf(text, sizeof text, "mix.wav: %.4f s at %d Hz, %d channels, peak %.2f dBFS", mix->frames() / 48000.0,
                    mix->rate, mix->channels, 20 * std::log10(std::max(peak, 1e-9f)));
      check(mix->rate == 48000 && mix->channels == 2 && peak < 1.0f, text);
      auto index = fs.readFile(dir + "/frames.json");
      auto frames = nlohmann::json::parse(index.isOk() ? *index : "", nullptr, false);
      long films = frames.is_discarded() ? -1 : static_cast<long>(frames["files"].size());
      long want = std::lround(films / scene->screen.fps * 48000);
      check(mix->frames() == want, "mix.wav lasts the film's " + std::to_string(films) + " frames (" +
                                       std::to_string(mix->frames()) + " samples, " + std::to_string(want) + " wanted)");
      std::vector<float> film = testing::decodeWithFfmpeg(dir + "/" + scene->name + ".mp4");
      int lag = 0;
      double r = testing::alignedCorrelation(mix->samples, film, 2048, &lag);
      std::snprintf(text, sizeof text, "film sound vs mix.wav: correlation %.5f at a lag of %d samples", r, lag);
      check(r >= 0.99 && std::abs(lag - 1024) <= 2, text);
    }
  }

  if (!scene->captions.empty() && scene->video.captions != "none") {
    const std::string vtt = dir + "/" + scene->name + ".vtt";
    auto text = fs.readFile(vtt);
    check(text.isOk() && text->rfind("WEBVTT\n", 0) == 0, scene->name + ".vtt starts with the WEBVTT signature");
    std::string srt = testing::commandOutput("ffmpeg -v error -i '" + vtt + "' -f srt - 2>&1");
    bool all = !srt.empty();
    for (auto& c : scene->captions) all = all && srt.find(c.text) != std::string::npos;
    check(all, scene->name + ".vtt parses (FFmpeg's WebVTT reader) and holds all " +
                   std::to_string(scene->captions.size()) + " captions");
  }
  std::printf("%d failed\n", failures);
  return failures ? 1 : 0;
}
