#include "stages/encode/encode_stage.h"

#include <cstdio>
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

class EncodeStage : public Stage {
 public:
  std::string name() const override { return "encode"; }
  std::string codeVersion() const override { return "encode-7"; }
  std::vector<std::string> dependsOn() const override { return {"render", "mix"}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    if (!scene.isOk()) return scene.status();
    auto frames = stageOutputs(ctx, "render", "frames/");
    if (!frames.isOk()) return frames.status();
    if (frames->empty()) return Status::failed("the render stage recorded no frames");
    auto sound = stageOutputs(ctx, "mix", kMixWav);
    if (!sound.isOk()) return sound.status();
    nlohmann::json settings = {
        {"fps", scene->screen.fps}, {"quality", scene->video.quality}, {"format", formatOf(ctx, *scene)}};
    return KeyParts{{"frames", frames->dump()},
                    {"video settings", settings.dump()},
                    {"sound", sound->dump()},
                    {"captions", captionsKey(*scene).dump()}};
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    std::vector<std::string> out{"encode.json"};
    if (scene.isOk() && formatOf(ctx, *scene) == "mp4") {
      out.push_back(scene->name + ".mp4");
      out.push_back("preview.mp4");
    }
    if (scene.isOk() && writesVtt(*scene)) out.push_back(scene->name + ".vtt");
    return out;
  }

  Status run(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    if (!scene.isOk()) return scene.status();
    auto frames = stageOutputs(ctx, "render", "frames/");
    if (!frames.isOk()) return frames.status();
    if (frames->empty()) return Status::failed("the render stage recorded no frames");
    std::vector<std::string> paths;
    for (auto& [name, hash] : frames->items()) paths.push_back(ctx.outPath(name));
    const double seconds = static_cast<double>(paths.size()) / scene->screen.fps;
    const std::vector<Caption> captions = captionsWithin(scene->captions, seconds);
    nlohmann::json report = {{"format", formatOf(ctx, *scene)}, {"frames", paths.size()}, {"seconds", seconds},
                             {"captions", scene->video.captions}, {"caption_lines", captions.size()}};
    if (formatOf(ctx, *scene) == "mp4") {
      EncodeSettings settings;
      settings.fps = scene->screen.fps;
      settings.quality = scene->video.quality;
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
      MuxInput mux;
      mux.seconds = seconds;
      mux.audio = sound ? &*sound : nullptr;
      if (scene->video.captions == "track") mux.captions = captions;
      const bool muxes = mux.audio || !mux.captions.empty();

      const std::string film = ctx.outPath(scene->name + ".mp4"), preview = ctx.outPath("preview.mp4");
      std::vector<VideoTarget> targets{{muxes ? film + kVideoOnly : film, 0},
                                       {muxes ? preview + kVideoOnly : preview, kPreviewWidth, kPreviewQuality, kPreviewPreset}};
      ctx.progress.start("encode", static_cast<long>(paths.size()));
      auto videos = encodeVideos(
          paths, targets, settings, [&](int done) { ctx.progress.update(done); },
          [] { return interruptRequested(); });
      ctx.progress.finish();
      if (!videos.isOk()) return videos.status();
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
    if (writesVtt(*scene))
      SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(scene->name + ".vtt"), webVtt(captions, seconds)));
    else
      SP_RETURN_IF_ERROR(ctx.fs.removeFile(ctx.outPath(scene->name + ".vtt")));  // captions taken out
    return ctx.fs.writeFileAtomic(ctx.outPath("encode.json"), report.dump(1) + "\n");
  }

 private:
  static std::string formatOf(const StageContext& ctx, const Scene& scene) {
    return ctx.options.format.empty() ? scene.video.format : ctx.options.format;
  }

  // A caption file beside the film, for `track` and `burn` (a player can still show it).
  static bool writesVtt(const Scene& scene) { return !scene.captions.empty() && scene.video.captions != "none"; }

  // What of the captions changes encode's outputs.
  static nlohmann::json captionsKey(const Scene& scene) {
    nlohmann::json lines = nlohmann::json::array();
    if (scene.video.captions != "none")
      for (auto& c : scene.captions) lines.push_back({c.start, c.end, c.text});
    return {{"mode", scene.video.captions}, {"lines", lines}};
  }

  // A stage's recorded outputs (name -> hash) whose names start with `prefix`, from its stamp.
  static StatusOr<nlohmann::json> stageOutputs(StageContext& ctx, const std::string& stage, const std::string& prefix) {
    auto stamp = StageEngine::readStamp(ctx.fs, ctx.outDir, stage);
    if (!stamp) return Status::failed("the " + stage + " stage has no readable record; run it first");
    nlohmann::json files = nlohmann::json::object();
    for (auto& [path, hash] : stamp->outputs)
      if (path.rfind(prefix, 0) == 0) files[path] = hash;
    return files;
  }
};

}  // namespace

std::unique_ptr<Stage> makeEncodeStage() { return std::make_unique<EncodeStage>(); }

}  // namespace sp
