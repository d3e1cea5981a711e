#include "stages/primary/primary_stage.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "formats/phase_file.h"
#include "formats/scene_file.h"
#include "pipeline/hash.h"
#include "pipeline/parallel.h"
#include "pipeline/unit_cache.h"
#include "motion/facing.h"
#include "stages/primary/keyframe_poses.h"
#include "stages/primary/phase_planner.h"

namespace sp {

using json = nlohmann::json;

namespace {

// Hash of everything one phase's plan depends on.
std::string phaseKey(const json& scene, const std::string& layer, size_t actor, size_t phase,
                     const std::string& planner, const Configuration& start, const Configuration& goal,
                     int facing) {
  json obstacles = json::array();
  for (auto& o : scene["objects"])
    if (o["layer"] == layer) obstacles.push_back(o);
  const json& a = scene["actors"][actor];
  KeyHasher h;
  h.add("code", kPrimaryCodeVersion)
      .add("planner", planner)
      .add("settings", scene["planner"].dump())
      .add("pattern", (a.contains("pattern") ? a["pattern"] : scene["pattern"]).dump())
      .add("from", a["keyframes"][phase].dump())
      .add("to", a["keyframes"][phase + 1].dump())
      .add("start", json(start).dump())
      .add("goal", json(goal).dump())
      .add("puppet", a["puppet"].dump())
      .add("obstacles", obstacles.dump())
      .add("screen", scene["screen"]["size"].dump())
      .add("phase", std::to_string(phase))
      .add("facing", std::to_string(facing));
  return h.hex();
}

std::string unsolvedMessage(const Scene& scene, const Actor& actor, size_t phase, const PhasePlan& plan) {
  const AttemptRecord& last = plan.attempts.back();
  std::ostringstream m;
  const KeyFrame& to = actor.keyframes[phase + 1];
  m << (to.where.empty() ? scene.file : to.where) << ": error: phase " << phase + 1 << " of actor '" << actor.name
    << "' (key frame " << phase + 1 << " at t = " << actor.keyframes[phase].time << " s to key frame " << phase + 2
    << " at t = " << to.time << " s) was not solved within " << scene.planner.iterations << " iterations over "
    << plan.attempts.size() << " attempt" << (plan.attempts.size() == 1 ? "" : "s") << " (last attempt: start tree "
    << last.startTree << " nodes, goal tree " << last.goalTree << " nodes); hint: raise planner.iterations in the "
    << "scene, or add a key frame between these two";
  return m.str();
}

// What planning one actor gives: its phases for plan.json, its build-log lines, the units it
// keeps and the seconds each planned phase took.
struct ActorPlan {
  PlanIndex::ActorPhases phases;
  std::vector<std::string> notes;
  std::vector<std::string> units;
  std::map<std::string, double> timings;
};

// One actor's collision worlds (facing right, and left where it turns), validators, key frame
// poses and facings.
struct ActorWorld {
  ActorWorld(const Scene& scene, const Actor& actor)
      : facings(keyFrameFacings(actor)),
        world(scene, actor.layer, actor.puppet),
        validator(world, scene.screen.size),
        poses(resolveKeyFrames(actor)) {
    // A phase is planned for the facing of its first key frame (the puppet turns at key frames).
    if (anyFacingLeft(facings)) {
      leftWorld = std::make_unique<CollisionWorld>(scene, actor.layer, actor.puppet, kFacingLeft);
      leftValidator = std::make_unique<ConfigurationValidator>(*leftWorld, scene.screen.size);
    }
  }
  FacedValidators validators() const {
    return FacedValidators{&validator, leftValidator ? leftValidator.get() : &validator};
  }
  std::vector<int> facings;
  CollisionWorld world;
  ConfigurationValidator validator;
  std::unique_ptr<CollisionWorld> leftWorld;
  std::unique_ptr<ConfigurationValidator> leftValidator;
  std::vector<Configuration> poses;
};

// Plans (or reuses) every phase of actor `a`; touches only its own files, unit records and `out`.
Status planActor(StageContext& ctx, const Scene& scene, const json& sceneJson, const ActorWorld& w, size_t a,
                        PlannerKind kind, UnitCache& cache, SharedProgress& progress, ActorPlan& out) {
  const Actor& actor = scene.actors[a];
  const MotionPattern& actorPattern = scene.patternOf(actor);
  const SwingPattern pattern = SwingPattern::fromScene(actorPattern);
  std::vector<std::string> groupNames;
  for (auto& g : actorPattern.groups) groupNames.push_back(g.name);
  const std::vector<int>& facings = w.facings;
  const FacedValidators validators = w.validators();
  const std::vector<Configuration>& poses = w.poses;
  out.phases = PlanIndex::ActorPhases{actor.name, {}};
  const size_t count = poses.size() - 1;
  for (size_t k = 0; k < count; ++k) {
    const std::string file = phaseFilePath(static_cast<int>(a), actor.name, static_cast<int>(k));
    const std::string unit = file.substr(std::string("primary/").size());
    out.units.push_back(unit);
    out.phases.phases.push_back({file, actor.keyframes[k].time, actor.keyframes[k + 1].time});
    const std::string key =
        phaseKey(sceneJson, actor.layer, a, k, ctx.options.planner, poses[k], poses[k + 1], facings[k]);
    const std::string label = "phase " + std::to_string(k + 1) + " of " + std::to_string(count);
    if (cache.fresh(unit, key, file)) {
      out.notes.push_back(actor.name + " " + label + " reused");
      progress.step();
      continue;
    }
    PhaseRequest request;
    request.validator = &validators.of(facings[k]);
    request.pattern = pattern;
    request.settings = scene.planner;
    request.kind = kind;
    request.start = poses[k];
    request.goal = poses[k + 1];
    request.phase = static_cast<int>(k);
    PhasePlan plan = planPhase(request);
    if (plan.outcome != PhaseOutcome::kSolved) {
      if (plan.outcome == PhaseOutcome::kUnsolved) return Status::failed(unsolvedMessage(scene, actor, k, plan));
      if (plan.outcome == PhaseOutcome::kInterrupted)
        return Status::interrupted("interrupted while planning " + label + " of " + actor.name);
      return Status::internal("primary: key frame pose became invalid after checking");
    }
    PhaseInfo info{actor.name, static_cast<int>(k), static_cast<int>(k), static_cast<int>(k + 1),
                   actor.keyframes[k].time, actor.keyframes[k + 1].time, ctx.options.planner, groupNames};
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(file), phaseFileJson(info, plan)));
    SP_RETURN_IF_ERROR(cache.record(unit, key, file));
    long taken = 0, refused = 0;
    for (auto& at : plan.attempts) taken += at.biasTaken, refused += at.biasRefused;
    std::ostringstream note;
    note << actor.name << " " << label << " planned (" << ctx.options.planner << "): " << plan.waypoints.size()
         << " waypoints, " << plan.iterations() << " iterations, " << plan.attempts.size() << " attempt(s), "
         << plan.collisionChecks() << " collision checks, Q_new' taken " << taken << " / refused " << refused
         << ", " << plan.seconds() << " s";
    out.notes.push_back(note.str());
    out.timings[file] = plan.seconds();
    progress.step();
  }
  return Status::ok();
}

}  // namespace

Status runPrimaryStage(StageContext& ctx) {
  auto scene = loadParsedScene(ctx);
  if (!scene.isOk()) return scene.status();
  auto kind = plannerKindFromName(ctx.options.planner);
  if (!kind) return Status::usage("unknown planner '" + ctx.options.planner + "' (biased or plain)");
  const json sceneJson = sceneJsonValue(*scene);
  SP_RETURN_IF_ERROR(ctx.fs.makeDirs(ctx.outPath("primary")));
  UnitCache cache(ctx.fs, ctx.outDir, "primary");
  auto sceneText = ctx.fs.readFile(scene->file);
  const std::string sourceText = sceneText.isOk() ? *sceneText : "";

  // Every actor's key frames are checked before anything is planned, so a bad key frame is
  // the first thing said. Actors plan independently (another actor is never an obstacle of
  // the primary plan), so with -j they plan side by side; what each produces is gathered in
  // actor order.
  std::vector<std::unique_ptr<ActorWorld>> worlds;
  for (const Actor& actor : scene->actors) {
    worlds.push_back(std::make_unique<ActorWorld>(*scene, actor));
    SP_RETURN_IF_ERROR(checkKeyFrames(actor, worlds.back()->poses, worlds.back()->validators(),
                                      worlds.back()->facings, scene->file, sourceText));
  }
  std::vector<ActorPlan> plans(scene->actors.size());
  long phaseCount = 0;
  for (const Actor& actor : scene->actors) phaseCount += static_cast<long>(actor.keyframes.size()) - 1;
  SharedProgress progress(ctx.progress, "primary", phaseCount);
  Status planned = forEachInParallel(scene->actors.size(), ctx.options.jobs, [&](size_t a) {
    return planActor(ctx, *scene, sceneJson, *worlds[a], a, *kind, cache, progress, plans[a]);
  });
  PlanIndex index;
  index.planner = ctx.options.planner;
  json timings = json::object();
  std::set<std::string> keep{"plan.json", "timings.json"};
  for (ActorPlan& plan : plans) {
    ctx.notes.insert(ctx.notes.end(), plan.notes.begin(), plan.notes.end());
    keep.insert(plan.units.begin(), plan.units.end());
    for (auto& [file, seconds] : plan.timings) timings[file] = seconds;
    index.actors.push_back(std::move(plan.phases));
  }
  SP_RETURN_IF_ERROR(planned);
  // Phase files of key frames that no longer exist would mislead later stages.
  for (auto& name : ctx.fs.listDir(ctx.outPath("primary")))
    if (!keep.count(name)) SP_RETURN_IF_ERROR(ctx.fs.removeFile(ctx.outPath("primary/" + name)));
  SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kPlanIndexJson), planIndexJson(index)));
  // Timings are not an output (they differ run to run) and never feed a key.
  if (!timings.empty())
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath("primary/timings.json"), timings.dump(1) + "\n"));
  return Status::ok();
}

}  // namespace sp
