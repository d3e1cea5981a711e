#include "stages/encode/encode_stage.h"

#include <cstdio>
#include <thread>
#include <nlohmann/json.hpp>

#include "formats/mix_file.h"
#include "formats/scene_file.h"
#include "pipeline/interrupt.h"
#include "pipeline/stage_engine.h"
#include "stages/encode/av_mux.h"
#include "stages/encode/caption_burn.h"
#include "stages/encode/video_writer.h"
#include "stages/encode/webvtt.h"

namespace sp {

namespace {

constexpr int kPreviewWidth = 480;
constexpr int kPreviewQuality = 60;  // crf 26: a quick look, a tenth of the film's bytes
constexpr const char* kVideoOnly = ".tmp.video.mp4";  // the H.264 alone, before the mux (a temp name)
constexpr const char* kAudioOnly = ".tmp.audio.mp4";  // the AAC alone, before the mux (a temp name)

// Encodes the sound into an audio-only MP4 on a thread of its own, from construction until
// finish(); the file is removed when this goes, however the stage ends.
class SoundWhileVideo {
 public:
  // Encodes nothing when `audio` is null.
  SoundWhileVideo(const DecodedAudio* audio, double seconds, int bitrate, std::string path) : path_(std::move(path)) {
    if (!audio) return;
    thread_ = std::thread([this, audio, seconds, bitrate] {
      auto encoded = encodeAacTrack(*audio, seconds, bitrate, path_, [] { return interruptRequested(); });
      status_ = encoded.status();
    });
  }
  ~SoundWhileVideo() {
    (void)finish();
    std::remove(path_.c_str());
  }
  SoundWhileVideo(const SoundWhileVideo&) = delete;
  SoundWhileVideo& operator=(const SoundWhileVideo&) = delete;

  // Waits for the encoding; how it went.
  Status finish() {
    if (thread_.joinable()) thread_.join();
    return status_;
  }

 private:
  std::string path_;
  Status status_ = Status::ok();
  std::thread thread_;
};

}  // namespace

Status runEncodeStage(StageContext& ctx) {
  auto scene = loadParsedScene(ctx);
  if (!scene.isOk()) return scene.status();
  auto frames = recordedStageOutputs(ctx, "render", "frames/");
  if (!frames.isOk()) return frames.status();
  if (frames->empty()) return Status::failed("the render stage recorded no frames");
  std::vector<std::string> paths;
  for (auto& [name, hash] : frames->items()) paths.push_back(ctx.outPath(name));
  const double seconds = static_cast<double>(paths.size()) / scene->screen.fps;
  const std::vector<Caption> captions = captionsWithin(scene->captions, seconds);
  nlohmann::json report = {{"format", encodeFormat(ctx, *scene)}, {"frames", paths.size()}, {"seconds", seconds},
                           {"captions", scene->video.captions}, {"caption_lines", captions.size()}};
  if (encodeFormat(ctx, *scene) == "mp4") {
    EncodeSettings settings;
    settings.fps = scene->screen.fps;
    settings.quality = scene->video.quality;
    settings.writtenFrames = ctx.frames;
    const size_t takenBefore = ctx.frames != nullptr ? ctx.frames->taken() : 0;
    std::unique_ptr<CaptionBurner> burner;
    if (scene->video.captions == "burn" && !captions.empty()) {
      auto made = CaptionBurner::make(captions, scene->screen.width, scene->screen.height);
      if (!made.isOk()) return made.status();
      burner = std::move(*made);
      settings.overlay = [&](int index, cv::Mat& frame) { burner->draw(index / scene->screen.fps, frame); };
    }
    // The sound: the mix stage's file, when the scene has clips.
    std::optional<DecodedAudio> sound;
    if (ctx.fs.exists(ctx.outPath(kMixWav)) && !scene->audio.empty()) {
      auto bytes = ctx.fs.readFile(ctx.outPath(kMixWav));
      if (!bytes.isOk()) return bytes.status();
      auto decoded = decodeAudio(*bytes);
      if (!decoded.isOk()) return Status::failed("encode: " + std::string(kMixWav) + ": " + decoded.status().message());
      sound = std::move(*decoded);
      SP_RETURN_IF_ERROR(checkMuxElements(true));
    }
    const std::string film = ctx.outPath(scene->name + ".mp4"), preview = ctx.outPath("preview.mp4");
    MuxInput mux;
    mux.seconds = seconds;
    if (sound) mux.audioTrack = film + kAudioOnly;  // encoded by soundTrack below
    if (scene->video.captions == "track") mux.captions = captions;
    const bool muxes = sound || !mux.captions.empty();

    std::vector<VideoTarget> targets{{muxes ? film + kVideoOnly : film, 0},
                                     {muxes ? preview + kVideoOnly : preview, kPreviewWidth, kPreviewQuality, kPreviewPreset}};
    // The video-only files wait for the mux, which removes them however it ends; removed here
    // too should the stage end before the mux (the sound's encoding failed or was interrupted).
    struct RemoveVideoOnly {
      const std::vector<VideoTarget>& targets;
      bool active;
      ~RemoveVideoOnly() {
        if (active)
          for (const VideoTarget& t : targets) std::remove(t.path.c_str());
      }
    } removeVideoOnly{targets, muxes};
    // The sound is encoded once, on a thread of its own while the video encodes, into an
    // audio-only MP4 that the mux copies into the film and the preview.
    SoundWhileVideo soundTrack(sound ? &*sound : nullptr, seconds, mux.audioBitrate, mux.audioTrack);
    ctx.progress.start("encode", static_cast<long>(paths.size()));
    auto videos = encodeVideos(
        paths, targets, settings, [&](int done) { ctx.progress.update(done); },
        [] { return interruptRequested(); });
    ctx.progress.finish();
    if (ctx.frames != nullptr)
      ctx.notes.push_back(std::to_string(ctx.frames->taken() - takenBefore) + " of " + std::to_string(paths.size()) +
                          " frames taken as the render stage of this build left them in memory, the rest decoded");
    Status soundDone = soundTrack.finish();
    if (!videos.isOk()) return videos.status();
    SP_RETURN_IF_ERROR(soundDone);
    if (muxes) {
      auto muxed = muxInto(mux, {{targets[0].path, film}, {targets[1].path, preview}}, static_cast<int>(paths.size()),
                           [] { return interruptRequested(); });
      if (!muxed.isOk()) return muxed.status();
      report["audio_codec"] = muxed->audioCodec.empty() ? nlohmann::json(nullptr) : nlohmann::json(muxed->audioCodec);
      report["audio_encoder"] = muxed->audioEncoder;
      report["subtitle_codec"] =
          muxed->subtitleCodec.empty() ? nlohmann::json(nullptr) : nlohmann::json(muxed->subtitleCodec);
    } else {
      report["audio_codec"] = nullptr;
      report["subtitle_codec"] = nullptr;
    }
    if (sound) {
      report["audio_rate"] = 48000;
      report["audio_channels"] = 2;
    }
    const EncodeResult& result = videos->front();
    report["codec"] = result.codec;
    report["encoder"] = result.encoder;
    report["crf"] = result.crf;
    report["preset"] = result.preset.empty() ? nlohmann::json(nullptr) : nlohmann::json(result.preset);
    report["warning"] = result.warning;
    if (!result.warning.empty()) ctx.notes.push_back("warning: " + result.warning);
    ctx.notes.push_back("wrote " + std::to_string(result.frames) + " frames (" + result.codec + ", " + result.encoder +
                        (result.crf >= 0 ? ", crf " + std::to_string(result.crf) : std::string()) +
                        (result.preset.empty() ? std::string() : ", preset " + result.preset) + ")" +
                        (sound ? " with AAC sound" : "") +
                        (mux.captions.empty() ? "" : ", " + std::to_string(captions.size()) + " captions in a track") +
                        (burner ? ", " + std::to_string(captions.size()) + " captions burnt in" : ""));
  }
  if (encodeWritesVtt(*scene))
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(scene->name + ".vtt"), webVtt(captions, seconds)));
  else
    SP_RETURN_IF_ERROR(ctx.fs.removeFile(ctx.outPath(scene->name + ".vtt")));  // captions taken out
  return ctx.fs.writeFileAtomic(ctx.outPath("encode.json"), report.dump(1) + "\n");
}

}  // namespace sp
