#include "stages/legs/legs_stage.h"

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "formats/motion_file.h"
#include "formats/scene_file.h"
#include "formats/trajectory_file.h"
#include "pipeline/hash.h"
#include "pipeline/interrupt.h"
#include "pipeline/diagnostic.h"
#include "pipeline/parallel.h"
#include "pipeline/unit_cache.h"
#include "stages/legs/avoidance.h"
#include "stages/legs/cast_order.h"
#include "stages/legs/dangling_parts.h"
#include "stages/legs/walk_metrics.h"

namespace sp {

using json = nlohmann::json;

namespace {

std::string statsNote(const std::string& actor, const LegMotionStats& s) {
  std::ostringstream note;
  note << actor << " legs: " << s.frames << " frames, " << s.framesCorrected << " corrected, mean BFS depth "
       << s.meanBfsDepth << " (max " << s.maxBfsDepth << ", " << s.searches << " searches, " << s.collisionChecks
       << " checks, " << s.posesProven << " poses proven colliding), no free pose in " << s.framesWithoutFreePose.size() << " frame(s)";
  if (!s.framesWithoutFreePose.empty()) {
    note << ":";
    for (size_t i = 0; i < s.framesWithoutFreePose.size() && i < 10; ++i) note << " " << s.framesWithoutFreePose[i];
    if (s.framesWithoutFreePose.size() > 10) note << " ...";
  }
  if (s.framesWithLegContact > 0) note << "; legs still touch an obstacle in " << s.framesWithLegContact << " frame(s)";
  note << "; " << s.footfalls << " footfalls, " << s.stance.framesGrounded << " frames grounded";
  if (s.stance.framesHeldByBody > 0) note << " (" << s.stance.framesHeldByBody << " held up by the body)";
  if (s.stance.framesTilted > 0) note << ", " << s.stance.framesTilted << " with the pelvis turned with the slope";
  return note.str();
}

// "file:line:col: error: ..." for an actor that cannot keep clear of `other` at time t.
Status blockedError(const Scene& scene, const Actor& actor, const AvoidanceResult& r, const std::string& sourceText) {
  std::string where;
  for (size_t k = 0; k < actor.avoid.size(); ++k)
    if (actor.avoid[k] == r.blockedBy && k < actor.avoidWhere.size()) where = actor.avoidWhere[k];
  if (where.empty()) where = actor.where;
  std::ostringstream m;
  m << "actor '" << actor.name << "' cannot keep clear of '" << r.blockedBy << "' at t = " << r.meetTime
    << " s: waiting, slowing down or hurrying (up to twice its pace) along its path does not get it past '"
    << r.blockedBy << "' and to its next key frame on time (no timing is clear after t = " << r.blockedTime
    << " s); hint: give '" << actor.name
    << "' more time (a later key frame), a key frame that waits, or a path that goes round";
  const SourceLocation location = where.empty() ? SourceLocation{scene.file, 0, 0} : parseLocation(where);
  return Status::failed(formatDiagnostic(location, m.str(), sourceText));
}

// Actor `a`'s entry: reused, or its legs rebuilt (retimed clear of the actors it avoids,
// whose entries are already in `entries`).
Status runActor(StageContext& ctx, const Scene& scene, const json& sceneJson, const std::string& sourceText,
                       size_t a, UnitCache& cache, std::vector<std::string>& entries, std::vector<std::string>& notes) {
  const Actor& actor = scene.actors[a];
  auto parts = legsActorKeyParts(ctx, sceneJson, a);
  if (!parts.isOk()) return parts.status();
  KeyHasher key;
  key.add("code", kLegsCodeVersion);
  for (auto& [name, value] : *parts) key.add(name, value);
  std::vector<size_t> avoidedIndices;
  for (const std::string& other : actor.avoid)
    for (size_t b = 0; b < scene.actors.size(); ++b)
      if (scene.actors[b].name == other) {
        key.add("avoided " + other, sha256Hex(entries[b]));
        avoidedIndices.push_back(b);
      }
  const std::string unit = legsUnitPath(actor.name);
  if (cache.fresh(unit, key.hex(), unit)) {
    auto text = ctx.fs.readFile(ctx.outPath(unit));
    if (!text.isOk()) return text.status();
    entries[a] = *text;
    notes.push_back(actor.name + " legs reused");
    return Status::ok();
  }

  auto trajectoryText = ctx.fs.readFile(ctx.outPath(trajectoryFilePath(static_cast<int>(a), actor.name)));
  if (!trajectoryText.isOk()) return trajectoryText.status();
  auto trajectory = trajectoryFromJson(*trajectoryText);
  if (!trajectory.isOk()) return trajectory.status();
  std::vector<TimedConfiguration> frames;
  std::vector<int> facings;
  for (const TrajectoryFrame& frame : trajectory->frames) frames.push_back({frame.t, frame.q}), facings.push_back(frame.facing);
  const NamedPolygons obstacles = sameLayerObstacles(scene, actor.layer);
  std::vector<KeyFrame> keys = actor.keyframes;  // each with its stance (the actor's where it names none)
  for (KeyFrame& k : keys)
    if (k.stance.empty()) k.stance = actor.stance;

  // The avoided actors' entries are read back only when this actor is rebuilt.
  std::vector<AvoidedActor> avoided;
  for (size_t b : avoidedIndices) {
    auto motion = motionActorFromJson(entries[b], legsUnitPath(scene.actors[b].name));
    if (!motion.isOk()) return motion.status();
    avoided.push_back({scene.actors[b].name, scene.actors[b].puppet, std::move(*motion)});
  }
  LegMotion motion;
  if (avoided.empty()) {
    auto legs = computeLegMotion(actor.puppet, obstacles, frames, legsStageSettings(), keys, facings);
    if (!legs.isOk()) return legs.status();
    motion = std::move(*legs);
  } else {
    AvoidanceRequest request;
    request.puppet = &actor.puppet;
    request.obstacles = &obstacles;
    request.frames = frames;
    request.facings = facings;
    request.keys = keys;
    request.avoided = std::move(avoided);
    request.settings = legsStageSettings();
    auto result = legMotionAvoiding(request);
    if (!result.isOk()) return result.status();
    if (result->outcome == AvoidanceOutcome::kBlocked) return blockedError(scene, actor, *result, sourceText);
    motion = std::move(result->motion);
    facings = std::move(result->facings);
    std::ostringstream note;
    note << actor.name << " keeps clear of";
    for (const std::string& other : actor.avoid) note << " " << other;
    note << ": " << result->framesRetimed << " of " << frames.size() << " frames retimed (" << result->rounds
         << " round" << (result->rounds == 1 ? "" : "s") << ")";
    notes.push_back(note.str());
  }
  motion.walk = measureWalk(actor.puppet, obstacles, motion.frames, facings, motion.stats.plantedFeet);
  // The dangling parts swing after the legs are made: one may hang from a leg.
  auto dangling = computeDanglingMotion(actor.puppet, obstacles, motion.frames, facings);
  if (!dangling.isOk()) return dangling.status();
  json stats = legMotionStatsJson(motion.stats);
  if (!actor.puppet.dangling.empty()) stats["dangling"] = danglingStatsJson(dangling->stats);
  entries[a] = motionActorJson(scene, actor, motion.frames, stats, walkMetricsJson(motion.walk), facings,
                               danglingByName(actor.puppet, *dangling));
  SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(unit), entries[a]));
  SP_RETURN_IF_ERROR(cache.record(unit, key.hex(), unit));
  notes.insert(notes.begin(), {statsNote(actor.name, motion.stats), actor.name + " " + walkMetricsLine(motion.walk)});
  return Status::ok();
}

}  // namespace

// Actors in cast order (an actor after those it avoids); each actor's entry is a unit, kept
// while its own inputs and the entries of the actors it avoids are unchanged. The actors of
// one level are independent: with -j they run side by side.
Status runLegsStage(StageContext& ctx) {
  auto scene = loadParsedScene(ctx);
  if (!scene.isOk()) return scene.status();
  if (scene->actors.empty()) return Status::badInput("legs: the scene has no actor");
  const json sceneJson = sceneJsonValue(*scene);
  SP_RETURN_IF_ERROR(ctx.fs.makeDirs(ctx.outPath("legs")));
  UnitCache cache(ctx.fs, ctx.outDir, "legs");
  auto sceneText = ctx.fs.readFile(scene->file);
  const std::string sourceText = sceneText.isOk() ? *sceneText : "";
  std::vector<std::string> entries(scene->actors.size());
  std::vector<std::vector<std::string>> notes(scene->actors.size());
  const double fps = scene->screen.fps;  // the trajectories' rate (secondary times every actor at it)
  SharedProgress progress(ctx.progress, "legs", static_cast<long>(scene->actors.size()));
  Status done = Status::ok();
  for (const std::vector<size_t>& level : castLevels(*scene)) {
    done = forEachInParallel(level.size(), ctx.options.jobs, [&](size_t k) -> Status {
      const size_t a = level[k];
      Status s = runActor(ctx, *scene, sceneJson, sourceText, a, cache, entries, notes[a]);
      progress.step();
      return s;
    });
    if (!done.isOk()) break;
  }
  for (auto& lines : notes) ctx.notes.insert(ctx.notes.end(), lines.begin(), lines.end());
  SP_RETURN_IF_ERROR(done);
  // Entries of actors no longer in the scene.
  std::set<std::string> keep;
  for (const Actor& actor : scene->actors) keep.insert(actor.name + ".json");
  for (const std::string& name : ctx.fs.listDir(ctx.outPath("legs")))
    if (!keep.count(name)) SP_RETURN_IF_ERROR(ctx.fs.removeFile(ctx.outPath("legs/" + name)));
  return ctx.fs.writeFileAtomic(ctx.outPath(kMotionJson), motionFileJson(fps, entries));
}

}  // namespace sp
