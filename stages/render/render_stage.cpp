#include "stages/render/render_stage.h"

#include "formats/frames_file.h"
#include "formats/motion_file.h"
#include "formats/scene_file.h"
#include "pipeline/hash.h"
#include "pipeline/stage_engine.h"
#include "stages/render/shader_sources.h"

namespace sp {

namespace {

class RenderStage : public Stage {
 public:
  RenderStage(RenderPoseSource source, StageRunsSource runs) : source_(source), runs_(runs) {}

  std::string name() const override { return "render"; }
  std::string codeVersion() const override { return kRenderCodeVersion; }
  std::vector<std::string> dependsOn() const override {
    return {source_ == RenderPoseSource::kMotionFile ? "legs" : "parse"};
  }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto sceneText = ctx.fs.readFile(ctx.outPath(kSceneJson));
    if (!sceneText.isOk()) return sceneText.status();
    std::string dir = shaderDirectory(ctx.fs);
    auto shaders = loadShaderSources(ctx.fs, dir);
    if (!shaders.isOk()) return shaders.status();
    KeyParts parts{{"scene.json", sceneJsonWithout(*sceneText, {"video", "audio", "captions"})}};  // video and sound are encode's and mix's
    for (auto& [file, text] : *shaders) parts["shader " + file] = text;
    if (source_ == RenderPoseSource::kMotionFile) {
      // motion.json's hash as the legs stage's record holds it (the engine checks that record's
      // outputs before this key): the file is megabytes, read and hashed again on every no-op
      // otherwise. Without a record, the file's own hash, which is the same value.
      auto legs = StageEngine::readStamp(ctx.fs, ctx.outDir, "legs");
      if (legs && legs->outputs.count(kMotionJson)) {
        parts["motion.json"] = legs->outputs.at(kMotionJson);
      } else {
        auto motion = ctx.fs.readFile(ctx.outPath(kMotionJson));
        if (!motion.isOk()) return motion.status();
        parts["motion.json"] = sha256Hex(*motion);
      }
    }
    return parts;
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    std::vector<std::string> files{kFramesIndexJson};
    auto text = ctx.fs.readFile(ctx.outPath(kFramesIndexJson));
    if (!text.isOk()) return files;
    auto index = framesIndexFromJson(*text);
    if (!index.isOk()) return files;
    files.insert(files.end(), index->files.begin(), index->files.end());
    return files;
  }

  Status run(StageContext& ctx) override { return runs_().render(source_, ctx); }

 private:
  RenderPoseSource source_;
  StageRunsSource runs_;
};

}  // namespace

std::unique_ptr<Stage> makeRenderStage(RenderPoseSource source, StageRunsSource runs) {
  return std::make_unique<RenderStage>(source, runs);
}

}  // namespace sp
