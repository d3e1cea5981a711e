#include "stages/parse/parse_stage.h"

#include "formats/scene_file.h"
#include "pipeline/input_limits.h"
#include "stages/parse/scene_parser.h"

namespace sp {

namespace {

class ParseStage : public Stage {
 public:
  std::string name() const override { return "parse"; }
  // 2: audio and captions in scene.json, files and outlines checked, puppets carry their foot contact
  // 3: facing and stance; 4: parts and objects from images (outlines traced, image_rect); 5: timing.easing walk
  std::string codeVersion() const override { return "parse-5"; }
  std::vector<std::string> dependsOn() const override { return {}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto text = ctx.fs.readFile(ctx.sceneFile, kMaxYamlFileBytes);
    if (!text.isOk())
      return Status::badInput(ctx.sceneFile + ": error: cannot read the scene file: " +
                              readErrorReason(text.status(), ctx.sceneFile));
    return KeyParts{{"scene file " + ctx.sceneFile, *text}};
  }

  std::vector<std::string> outputs(StageContext&) override { return {kSceneJson, kSourceMapJson}; }

  Status run(StageContext& ctx) override {
    ParseDeps deps;
    auto scene = parseSceneFile(ctx.fs, ctx.sceneFile, deps);
    if (!scene.isOk()) return scene.status();
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kSceneJson), sceneToJson(*scene)));
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kSourceMapJson), sourceMapJson(*scene)));
    ctx.discoveredInputs = deps.files;
    ctx.notes.push_back("read " + std::to_string(deps.files.size()) + " puppet and asset files");
    return Status::ok();
  }
};

}  // namespace

std::unique_ptr<Stage> makeParseStage() { return std::make_unique<ParseStage>(); }

}  // namespace sp
