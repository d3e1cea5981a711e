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

std::string unitKey(const KeyParts& parts) {
  KeyHasher h;
  h.add("code", kSecondaryCodeVersion);
  for (auto& [name, value] : parts) h.add(name, value);
  return h.hex();
}

}  // namespace

// Each actor's trajectory is a unit: an actor whose inputs did not change keeps its file.
// Actors are independent here, so with -j they are timed side by side.
Status runSecondaryStage(StageContext& ctx) {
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
    auto parts = secondaryActorKeyParts(ctx, sceneJson, a);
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

}  // namespace sp
