#include "stages/primary/primary_stage.h"

#include "formats/phase_file.h"
#include "formats/scene_file.h"
#include "pipeline/hash.h"

namespace sp {

namespace {

class PrimaryStage : public Stage {
 public:
  explicit PrimaryStage(StageRunsSource runs) : runs_(runs) {}
  std::string name() const override { return "primary"; }
  std::string codeVersion() const override { return kPrimaryCodeVersion; }
  std::vector<std::string> dependsOn() const override { return {"parse"}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto text = ctx.fs.readFile(ctx.outPath(kSceneJson));
    if (!text.isOk()) return text.status();
    // The whole scene but the render and video settings and the sound, which planning never reads.
    return KeyParts{{"scene.json", sha256Hex(sceneJsonWithout(*text, {"render", "video", "audio", "captions"}))},
                    {"--planner", ctx.options.planner}};
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    std::vector<std::string> files{kPlanIndexJson};
    auto scene = loadParsedScene(ctx);
    if (!scene.isOk()) return files;
    for (size_t a = 0; a < scene->actors.size(); ++a)
      for (size_t k = 0; k + 1 < scene->actors[a].keyframes.size(); ++k)
        files.push_back(phaseFilePath(static_cast<int>(a), scene->actors[a].name, static_cast<int>(k)));
    return files;
  }

  Status run(StageContext& ctx) override { return runs_().primary(ctx); }

 private:
  StageRunsSource runs_;
};

}  // namespace

std::unique_ptr<Stage> makePrimaryStage(StageRunsSource runs) { return std::make_unique<PrimaryStage>(runs); }

}  // namespace sp
