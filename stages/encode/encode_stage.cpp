#include "stages/encode/encode_stage.h"

#include <nlohmann/json.hpp>

#include "formats/scene_file.h"
#include "pipeline/interrupt.h"
#include "pipeline/stage_engine.h"
#include "stages/encode/video_writer.h"

namespace sp {

namespace {

constexpr int kPreviewWidth = 480;
constexpr int kPreviewQuality = 60;  // crf 26: a quick look, a tenth of the film's bytes

class EncodeStage : public Stage {
 public:
  std::string name() const override { return "encode"; }
  std::string codeVersion() const override { return "encode-2"; }
  std::vector<std::string> dependsOn() const override { return {"render"}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    if (!scene.isOk()) return scene.status();
    auto frames = renderedFrames(ctx);
    if (!frames.isOk()) return frames.status();
    nlohmann::json settings = {
        {"fps", scene->screen.fps}, {"quality", scene->video.quality}, {"format", formatOf(ctx, *scene)}};
    return KeyParts{{"frames", frames->dump()}, {"video settings", settings.dump()}};
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    std::vector<std::string> out{"encode.json"};
    if (scene.isOk() && formatOf(ctx, *scene) == "mp4") {
      out.push_back(scene->name + ".mp4");
      out.push_back("preview.mp4");
    }
    return out;
  }

  Status run(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    if (!scene.isOk()) return scene.status();
    auto frames = renderedFrames(ctx);
    if (!frames.isOk()) return frames.status();
    std::vector<std::string> paths;
    for (auto& [name, hash] : frames->items()) paths.push_back(ctx.outPath(name));
    nlohmann::json report = {{"format", formatOf(ctx, *scene)}, {"frames", paths.size()}};
    if (formatOf(ctx, *scene) == "mp4") {
      EncodeSettings settings;
      settings.fps = scene->screen.fps;
      settings.quality = scene->video.quality;
      std::vector<VideoTarget> targets{{ctx.outPath(scene->name + ".mp4"), 0},
                                       {ctx.outPath("preview.mp4"), kPreviewWidth, kPreviewQuality}};
      ctx.progress.start("encode", static_cast<long>(paths.size()));
      auto videos = encodeVideos(
          paths, targets, settings, [&](int done) { ctx.progress.update(done); },
          [] { return interruptRequested(); });
      ctx.progress.finish();
      if (!videos.isOk()) return videos.status();
      const EncodeResult& film = videos->front();
      report["codec"] = film.codec;
      report["encoder"] = film.encoder;
      report["crf"] = film.crf;
      report["warning"] = film.warning;
      if (!film.warning.empty()) ctx.notes.push_back("warning: " + film.warning);
      ctx.notes.push_back("wrote " + std::to_string(film.frames) + " frames (" + film.codec + ", " + film.encoder +
                          (film.crf >= 0 ? ", crf " + std::to_string(film.crf) : std::string()) + ")");
    }
    return ctx.fs.writeFileAtomic(ctx.outPath("encode.json"), report.dump(1) + "\n");
  }

 private:
  static std::string formatOf(const StageContext& ctx, const Scene& scene) {
    return ctx.options.format.empty() ? scene.video.format : ctx.options.format;
  }

  // The render stage's frames (name -> hash), in order, from its stamp.
  static StatusOr<nlohmann::json> renderedFrames(StageContext& ctx) {
    auto stamp = StageEngine::readStamp(ctx.fs, ctx.outDir, "render");
    if (!stamp) return Status::failed("the render stage has no readable record; render first");
    nlohmann::json frames = nlohmann::json::object();
    for (auto& [path, hash] : stamp->outputs)
      if (path.rfind("frames/", 0) == 0) frames[path] = hash;
    if (frames.empty()) return Status::failed("the render stage recorded no frames");
    return frames;
  }
};

}  // namespace

std::unique_ptr<Stage> makeEncodeStage() { return std::make_unique<EncodeStage>(); }

}  // namespace sp
