#include "stages/parse/parse_stage.h"

#include <nlohmann/json.hpp>

#include "stages/parse/scene_parser.h"

namespace sp {

namespace {

class ParseStage : public Stage {
 public:
  std::string name() const override { return "parse"; }
  std::string codeVersion() const override { return "parse-2"; }  // 2: puppets carry their foot contact
  std::vector<std::string> dependsOn() const override { return {}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto text = ctx.fs.readFile(ctx.sceneFile);
    if (!text.isOk()) return Status::badInput(ctx.sceneFile + ": error: cannot read scene file");
    return KeyParts{{"scene file " + ctx.sceneFile, *text}};
  }

  std::vector<std::string> outputs(StageContext&) override { return {kSceneJson, kSourceMapJson}; }

  Status run(StageContext& ctx) override {
    ParseDeps deps;
    auto scene = parseSceneFile(ctx.fs, ctx.sceneFile, deps);
    if (!scene.isOk()) return scene.status();
    nlohmann::json map;
    for (auto& actor : scene->actors) {
      nlohmann::json frames = nlohmann::json::array();
      for (auto& k : actor.keyframes) frames.push_back(k.where);
      map["actors"][actor.name]["keyframes"] = frames;
    }
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kSceneJson), sceneToJson(*scene)));
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kSourceMapJson), map.dump(1) + "\n"));
    ctx.discoveredInputs = deps.files;
    ctx.notes.push_back("read " + std::to_string(deps.files.size()) + " puppet and asset files");
    return Status::ok();
  }
};

}  // namespace

std::unique_ptr<Stage> makeParseStage() { return std::make_unique<ParseStage>(); }

StatusOr<Scene> loadParsedScene(StageContext& ctx) {
  auto text = ctx.fs.readFile(ctx.outPath(kSceneJson));
  if (!text.isOk()) return text.status();
  auto scene = sceneFromJson(*text);
  if (!scene.isOk()) return scene.status();
  auto map = ctx.fs.readFile(ctx.outPath(kSourceMapJson));
  if (map.isOk()) {
    auto j = nlohmann::json::parse(*map, nullptr, false);
    for (auto& actor : scene->actors) {
      if (j.is_discarded() || !j.contains("actors") || !j["actors"].contains(actor.name)) continue;
      auto& frames = j["actors"][actor.name]["keyframes"];
      for (size_t i = 0; i < actor.keyframes.size() && i < frames.size(); ++i)
        actor.keyframes[i].where = frames[i].get<std::string>();
    }
  }
  return scene;
}

}  // namespace sp
