#include "stages/secondary/secondary_stage.h"

#include <nlohmann/json.hpp>

#include "formats/phase_file.h"
#include "formats/scene_file.h"
#include "formats/trajectory_file.h"
#include "pipeline/hash.h"

namespace sp {

using json = nlohmann::json;

// Everything one actor's trajectory depends on: the parts of scene.json it reads and the content
// of its phase files. Another actor's edit leaves it unchanged.
StatusOr<KeyParts> secondaryActorKeyParts(StageContext& ctx, const json& scene, size_t a) {
  const json& actor = scene["actors"][a];
  json obstacles = json::array();
  for (auto& o : scene["objects"])
    if (o["layer"] == actor["layer"]) obstacles.push_back(o);
  KeyParts parts{{"timing", scene["timing"].dump()},
                 {"screen", json{{"fps", scene["screen"]["fps"]}, {"size", scene["screen"]["size"]}}.dump()},
                 {"pattern", (actor.contains("pattern") ? actor["pattern"] : scene["pattern"]).dump()},
                 {"seed", scene["planner"]["seed"].dump()},
                 {"actor", actor.dump()},
                 {"obstacles", obstacles.dump()}};
  const size_t phases = actor["keyframes"].size() > 0 ? actor["keyframes"].size() - 1 : 0;
  for (size_t k = 0; k < phases; ++k) {
    const std::string file = phaseFilePath(static_cast<int>(a), actor["name"].get<std::string>(), static_cast<int>(k));
    auto phase = ctx.fs.readFile(ctx.outPath(file));
    if (!phase.isOk()) return phase.status();
    parts[file] = sha256Hex(*phase);
  }
  return parts;
}

namespace {

class SecondaryStage : public Stage {
 public:
  explicit SecondaryStage(StageRunsSource runs) : runs_(runs) {}
  std::string name() const override { return "secondary"; }
  std::string codeVersion() const override { return kSecondaryCodeVersion; }
  std::vector<std::string> dependsOn() const override { return {"primary"}; }

  // Every actor's parts, prefixed by the actor's name (a change names the actor that changed).
  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto scene = readSceneJsonValue(ctx, "secondary");
    if (!scene.isOk()) return scene.status();
    return perActorKeyParts(*scene, [&](size_t a) { return secondaryActorKeyParts(ctx, *scene, a); });
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    std::vector<std::string> files;
    auto scene = readSceneJsonValue(ctx, "secondary");
    if (!scene.isOk()) return {kTrajectoryFile};
    for (size_t a = 0; a < (*scene)["actors"].size(); ++a)
      files.push_back(trajectoryFilePath(static_cast<int>(a), (*scene)["actors"][a]["name"].get<std::string>()));
    return files;
  }

  Status run(StageContext& ctx) override { return runs_().secondary(ctx); }

 private:
  StageRunsSource runs_;
};

}  // namespace

std::unique_ptr<Stage> makeSecondaryStage(StageRunsSource runs) { return std::make_unique<SecondaryStage>(runs); }

}  // namespace sp
