#include "stages/secondary/secondary_stage.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "formats/phase_file.h"
#include "formats/scene_file.h"
#include "motion/seeded_sampler.h"
#include "pipeline/hash.h"
#include "stages/secondary/secondary_motion.h"

namespace sp {

using json = nlohmann::json;

namespace {

// The figures of the stage, for the build log.
std::string figuresNote(const Trajectory& t) {
  std::ostringstream m;
  m << t.actor << ": " << t.frames.size() << " frames at " << t.fps << " fps; pelvis path "
    << t.stats.pathLengthBefore << " m -> " << t.stats.pathLengthAfter << " m, pelvis jerk (RMS) "
    << t.stats.pelvisJerkBefore << " -> " << t.stats.pelvisJerkAfter << " m/s^3, swing followed on "
    << t.stats.swingFollowedShare * 100 << " % of frames; smoothing per phase:";
  for (auto& s : t.stats.smoothing) m << " " << s;
  return m.str();
}

class SecondaryStage : public Stage {
 public:
  std::string name() const override { return "secondary"; }
  std::string codeVersion() const override { return kSecondaryCodeVersion; }
  std::vector<std::string> dependsOn() const override { return {"primary"}; }

  // The parts of scene.json the stage uses and the content of the first actor's phase files.
  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto text = ctx.fs.readFile(ctx.outPath(kSceneJson));
    if (!text.isOk()) return text.status();
    json scene = json::parse(*text, nullptr, false);
    if (scene.is_discarded() || scene["actors"].empty()) return Status::ioError("secondary: scene.json is unreadable");
    const json& actor = scene["actors"][0];
    json obstacles = json::array();
    for (auto& o : scene["objects"])
      if (o["layer"] == actor["layer"]) obstacles.push_back(o);
    KeyParts parts{{"timing", scene["timing"].dump()},
                   {"screen", json{{"fps", scene["screen"]["fps"]}, {"size", scene["screen"]["size"]}}.dump()},
                   {"pattern", scene["pattern"].dump()},
                   {"seed", scene["planner"]["seed"].dump()},
                   {"actor", actor.dump()},
                   {"obstacles", obstacles.dump()}};
    const size_t phases = actor["keyframes"].size() > 0 ? actor["keyframes"].size() - 1 : 0;
    for (size_t k = 0; k < phases; ++k) {
      const std::string file = phaseFilePath(0, actor["name"].get<std::string>(), static_cast<int>(k));
      auto phase = ctx.fs.readFile(ctx.outPath(file));
      if (!phase.isOk()) return phase.status();
      parts[file] = sha256Hex(*phase);
    }
    return parts;
  }

  std::vector<std::string> outputs(StageContext&) override { return {kTrajectoryFile}; }

  Status run(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    if (!scene.isOk()) return scene.status();
    if (scene->actors.empty()) return Status::badInput("secondary: the scene has no actor");
    const Actor& actor = scene->actors[0];
    SecondaryRequest request;
    request.scene = &*scene;
    request.actor = 0;
    request.seed = deriveSeed(scene->planner.seed, 0, 7001);
    for (size_t k = 0; k + 1 < actor.keyframes.size(); ++k) {
      auto text = ctx.fs.readFile(ctx.outPath(phaseFilePath(0, actor.name, static_cast<int>(k))));
      if (!text.isOk()) return text.status();
      auto waypoints = readPhaseWaypoints(*text);
      if (!waypoints.isOk()) return waypoints.status();
      request.phases.push_back({actor.keyframes[k].time, actor.keyframes[k + 1].time, std::move(*waypoints)});
    }
    ctx.progress.start("secondary " + actor.name, 1);
    auto trajectory = planSecondaryMotion(request);
    ctx.progress.update(1);
    ctx.progress.finish();
    if (!trajectory.isOk()) return trajectory.status();
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kTrajectoryFile), trajectoryToJson(*trajectory)));
    ctx.notes.push_back(figuresNote(*trajectory));
    return Status::ok();
  }
};

}  // namespace

std::unique_ptr<Stage> makeSecondaryStage() { return std::make_unique<SecondaryStage>(); }

}  // namespace sp
