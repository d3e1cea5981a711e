#include "stages/parse/parse_stage.h"

#include "formats/scene_file.h"
#include "pipeline/input_limits.h"

namespace sp {

namespace {

class ParseStage : public Stage {
 public:
  explicit ParseStage(StageRunsSource runs) : runs_(runs) {}
  std::string name() const override { return "parse"; }
  // 2: audio and captions in scene.json, files and outlines checked, puppets carry their foot contact
  // 3: facing and stance; 4: parts and objects from images (outlines traced, image_rect); 5: timing.easing walk; 6: walk is the default easing
  std::string codeVersion() const override { return "parse-6"; }
  std::vector<std::string> dependsOn() const override { return {}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto text = ctx.fs.readFile(ctx.sceneFile, kMaxYamlFileBytes);
    if (!text.isOk())
      return Status::badInput(ctx.sceneFile + ": error: cannot read the scene file: " +
                              readErrorReason(text.status(), ctx.sceneFile));
    return KeyParts{{"scene file " + ctx.sceneFile, *text}};
  }

  std::vector<std::string> outputs(StageContext&) override { return {kSceneJson, kSourceMapJson}; }

  Status run(StageContext& ctx) override { return runs_().parse(ctx); }

 private:
  StageRunsSource runs_;
};

}  // namespace

std::unique_ptr<Stage> makeParseStage(StageRunsSource runs) { return std::make_unique<ParseStage>(runs); }

}  // namespace sp
