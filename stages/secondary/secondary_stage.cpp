#include "stages/secondary/secondary_stage.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "formats/phase_file.h"
#include "formats/scene_file.h"
#include "motion/seeded_sampler.h"
#include "pipeline/hash.h"
#include "pipeline/parallel.h"
#include "pipeline/unit_cache.h"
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

// Everything one actor's trajectory depends on: the parts of scene.json it reads and the content
// of its phase files. Another actor's edit leaves it unchanged.
StatusOr<KeyParts> actorKeyParts(StageContext& ctx, const json& scene, size_t a) {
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

std::string unitKey(const KeyParts& parts) {
  KeyHasher h;
  h.add("code", kSecondaryCodeVersion);
  for (auto& [name, value] : parts) h.add(name, value);
  return h.hex();
}

class SecondaryStage : public Stage {
 public:
  std::string name() const override { return "secondary"; }
  std::string codeVersion() const override { return kSecondaryCodeVersion; }
  std::vector<std::string> dependsOn() const override { return {"primary"}; }

  // Every actor's parts, prefixed by the actor's name (a change names the actor that changed).
  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto scene = readSceneJsonValue(ctx, "secondary");
    if (!scene.isOk()) return scene.status();
    return perActorKeyParts(*scene, [&](size_t a) { return actorKeyParts(ctx, *scene, a); });
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    std::vector<std::string> files;
    auto scene = readSceneJsonValue(ctx, "secondary");
    if (!scene.isOk()) return {kTrajectoryFile};
    for (size_t a = 0; a < (*scene)["actors"].size(); ++a)
      files.push_back(trajectoryFilePath(static_cast<int>(a), (*scene)["actors"][a]["name"].get<std::string>()));
    return files;
  }

  // Each actor's trajectory is a unit: an actor whose inputs did not change keeps its file.
  // Actors are independent here, so with -j they are timed side by side.
  Status run(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    if (!scene.isOk()) return scene.status();
    if (scene->actors.empty()) return Status::badInput("secondary: the scene has no actor");
    const json sceneJson = sceneJsonValue(*scene);
    UnitCache cache(ctx.fs, ctx.outDir, "secondary");
    std::vector<std::string> notes(scene->actors.size());
    SharedProgress progress(ctx.progress, "secondary", static_cast<long>(scene->actors.size()));
    Status done = forEachInParallel(scene->actors.size(), ctx.options.jobs, [&](size_t a) -> Status {
      const Actor& actor = scene->actors[a];
      const std::string file = trajectoryFilePath(static_cast<int>(a), actor.name);
      auto parts = actorKeyParts(ctx, sceneJson, a);
      if (!parts.isOk()) return parts.status();
      const std::string key = unitKey(*parts);
      if (cache.fresh(file, key, file)) {
        notes[a] = actor.name + " trajectory reused";
        progress.step();
        return Status::ok();
      }
      SecondaryRequest request;
      request.scene = &*scene;
      request.actor = a;
      // The first actor's stream as before; the others' from their index.
      request.seed = deriveSeed(scene->planner.seed, static_cast<int>(a), 7001);
      for (size_t k = 0; k + 1 < actor.keyframes.size(); ++k) {
        auto text = ctx.fs.readFile(ctx.outPath(phaseFilePath(static_cast<int>(a), actor.name, static_cast<int>(k))));
        if (!text.isOk()) return text.status();
        auto waypoints = readPhaseWaypoints(*text);
        if (!waypoints.isOk()) return waypoints.status();
        request.phases.push_back({actor.keyframes[k].time, actor.keyframes[k + 1].time, std::move(*waypoints)});
      }
      auto trajectory = planSecondaryMotion(request);
      progress.step();
      if (!trajectory.isOk()) return trajectory.status();
      SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(file), trajectoryToJson(*trajectory)));
      SP_RETURN_IF_ERROR(cache.record(file, key, file));
      notes[a] = figuresNote(*trajectory);
      return Status::ok();
    });
    for (const std::string& note : notes)
      if (!note.empty()) ctx.notes.push_back(note);
    return done;
  }
};

}  // namespace

std::unique_ptr<Stage> makeSecondaryStage() { return std::make_unique<SecondaryStage>(); }

}  // namespace sp
