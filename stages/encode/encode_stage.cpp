#include "stages/encode/encode_stage.h"

#include "formats/mix_file.h"
#include "formats/scene_file.h"
#include "pipeline/stage_engine.h"

namespace sp {

std::string encodeFormat(const StageContext& ctx, const Scene& scene) {
  return ctx.options.format.empty() ? scene.video.format : ctx.options.format;
}

bool encodeWritesVtt(const Scene& scene) { return !scene.captions.empty() && scene.video.captions != "none"; }

StatusOr<nlohmann::json> recordedStageOutputs(StageContext& ctx, const std::string& stage, const std::string& prefix) {
  auto stamp = StageEngine::readStamp(ctx.fs, ctx.outDir, stage);
  if (!stamp) return Status::failed("the " + stage + " stage has no readable record; run it first");
  nlohmann::json files = nlohmann::json::object();
  for (auto& [path, hash] : stamp->outputs)
    if (path.rfind(prefix, 0) == 0) files[path] = hash;
  return files;
}

namespace {

// What of the captions changes encode's outputs.
nlohmann::json captionsKey(const Scene& scene) {
  nlohmann::json lines = nlohmann::json::array();
  if (scene.video.captions != "none")
    for (auto& c : scene.captions) lines.push_back({c.start, c.end, c.text});
  return {{"mode", scene.video.captions}, {"lines", lines}};
}

class EncodeStage : public Stage {
 public:
  explicit EncodeStage(StageRunsSource runs) : runs_(runs) {}
  std::string name() const override { return "encode"; }
  std::string codeVersion() const override { return "encode-7"; }
  std::vector<std::string> dependsOn() const override { return {"render", "mix"}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    if (!scene.isOk()) return scene.status();
    auto frames = recordedStageOutputs(ctx, "render", "frames/");
    if (!frames.isOk()) return frames.status();
    if (frames->empty()) return Status::failed("the render stage recorded no frames");
    auto sound = recordedStageOutputs(ctx, "mix", kMixWav);
    if (!sound.isOk()) return sound.status();
    nlohmann::json settings = {
        {"fps", scene->screen.fps}, {"quality", scene->video.quality}, {"format", encodeFormat(ctx, *scene)}};
    return KeyParts{{"frames", frames->dump()},
                    {"video settings", settings.dump()},
                    {"sound", sound->dump()},
                    {"captions", captionsKey(*scene).dump()}};
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    std::vector<std::string> out{"encode.json"};
    if (scene.isOk() && encodeFormat(ctx, *scene) == "mp4") {
      out.push_back(scene->name + ".mp4");
      out.push_back("preview.mp4");
    }
    if (scene.isOk() && encodeWritesVtt(*scene)) out.push_back(scene->name + ".vtt");
    return out;
  }

  Status run(StageContext& ctx) override { return runs_().encode(ctx); }

 private:
  StageRunsSource runs_;
};

}  // namespace

std::unique_ptr<Stage> makeEncodeStage(StageRunsSource runs) { return std::make_unique<EncodeStage>(runs); }

}  // namespace sp
