#include "stages/legs/legs_stage.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "formats/motion_file.h"
#include "formats/scene_file.h"
#include "formats/trajectory_file.h"
#include "pipeline/hash.h"
#include "stages/legs/walk_metrics.h"

namespace sp {

using json = nlohmann::json;

LegMotionSettings legsStageSettings() { return LegMotionSettings{}; }

namespace {

// Canonical text of the settings, for the key.
std::string settingsText(const LegMotionSettings& s) {
  return json{{"internal_step", s.internalStep},
              {"contact_every", s.contactEvery},
              {"grid_step", s.search.gridStep},
              {"max_depth", s.search.maxDepth},
              {"gravity", {s.gravity.x(), s.gravity.y()}},
              {"foot_contact", s.footContact},
              {"soft_zone", s.softZone},
              {"soft_stiffness", s.softStiffness},
              {"key_blend", s.keyBlend},
              {"swing_smoothing", {s.swingSmoothing, s.swingSmoothingTap}},
              {"stance", {s.stance.reachMargin, s.stance.reachBand, s.stance.footSpan, s.stance.keyBlend,
                          s.stance.smoothTime}}}
      .dump();
}

// The actor the trajectory is about.
StatusOr<size_t> actorIndex(const Scene& scene, const std::string& name) {
  for (size_t a = 0; a < scene.actors.size(); ++a)
    if (scene.actors[a].name == name) return a;
  return Status::badInput("trajectory.json: actor '" + name + "' is not in the scene");
}

std::string statsNote(const std::string& actor, const LegMotionStats& s) {
  std::ostringstream note;
  note << actor << " legs: " << s.frames << " frames, " << s.framesCorrected << " corrected, mean BFS depth "
       << s.meanBfsDepth << " (max " << s.maxBfsDepth << ", " << s.searches << " searches, " << s.collisionChecks
       << " checks), no free pose in " << s.framesWithoutFreePose.size() << " frame(s)";
  if (!s.framesWithoutFreePose.empty()) {
    note << ":";
    for (size_t i = 0; i < s.framesWithoutFreePose.size() && i < 10; ++i) note << " " << s.framesWithoutFreePose[i];
    if (s.framesWithoutFreePose.size() > 10) note << " ...";
  }
  if (s.framesWithLegContact > 0) note << "; legs still touch an obstacle in " << s.framesWithLegContact << " frame(s)";
  note << "; " << s.footfalls << " footfalls, " << s.stance.framesGrounded << " frames grounded";
  if (s.stance.framesHeldByBody > 0) note << " (" << s.stance.framesHeldByBody << " held up by the body)";
  return note.str();
}

// What the stage reads: the trajectory (and its text, for the key), the scene, which actor.
struct LegsInputs {
  std::string trajectoryText;
  Trajectory trajectory;
  Scene scene;
  size_t actor = 0;
};

StatusOr<LegsInputs> loadInputs(StageContext& ctx) {
  LegsInputs in;
  auto text = ctx.fs.readFile(ctx.outPath(kTrajectoryFile));
  if (!text.isOk()) return text.status();
  in.trajectoryText = *text;
  auto trajectory = trajectoryFromJson(*text);
  if (!trajectory.isOk()) return trajectory.status();
  in.trajectory = *trajectory;
  auto scene = loadParsedScene(ctx);
  if (!scene.isOk()) return scene.status();
  in.scene = *scene;
  auto a = actorIndex(in.scene, in.trajectory.actor);
  if (!a.isOk()) return a.status();
  in.actor = *a;
  return in;
}

class LegsStage : public Stage {
 public:
  std::string name() const override { return "legs"; }
  std::string codeVersion() const override { return kLegsCodeVersion; }
  std::vector<std::string> dependsOn() const override { return {"secondary"}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto in = loadInputs(ctx);
    if (!in.isOk()) return in.status();
    const json sceneJson = sceneJsonValue(in->scene);
    const size_t a = in->actor;
    const std::string layer = in->scene.actors[a].layer;
    json obstacles = json::array();
    for (const json& o : sceneJson["objects"])
      if (o["layer"] == layer) obstacles.push_back(o);
    return KeyParts{{kTrajectoryFile, sha256Hex(in->trajectoryText)},
                    {"puppet", sha256Hex(sceneJson["actors"][a]["puppet"].dump())},
                    {"layer", layer},
                    {"obstacles", sha256Hex(obstacles.dump())},
                    {"keyframes", sha256Hex(sceneJson["actors"][a]["keyframes"].dump())},
                    {"stance", sceneJson["actors"][a].value("stance", std::string("ground"))},
                    {"settings", settingsText(legsStageSettings())}};
  }

  std::vector<std::string> outputs(StageContext&) override { return {kMotionJson}; }

  Status run(StageContext& ctx) override {
    auto in = loadInputs(ctx);
    if (!in.isOk()) return in.status();
    const Scene& scene = in->scene;
    const Trajectory& trajectory = in->trajectory;
    const Actor& actor = scene.actors[in->actor];
    ctx.progress.start("legs " + actor.name, 1);
    std::vector<TimedConfiguration> frames;
    std::vector<int> facings;
    for (const TrajectoryFrame& frame : trajectory.frames) frames.push_back({frame.t, frame.q}), facings.push_back(frame.facing);
    const NamedPolygons obstacles = sameLayerObstacles(scene, actor.layer);
    std::vector<KeyFrame> keys = actor.keyframes;  // each with its stance (the actor's where it names none)
    for (KeyFrame& key : keys)
      if (key.stance.empty()) key.stance = actor.stance;
    auto motion = computeLegMotion(actor.puppet, obstacles, frames, legsStageSettings(), keys, facings);
    if (!motion.isOk()) return motion.status();
    motion->walk = measureWalk(actor.puppet, obstacles, motion->frames, facings, motion->stats.plantedFeet);
    ctx.progress.update(1);
    ctx.progress.finish();
    SP_RETURN_IF_ERROR(
        ctx.fs.writeFileAtomic(ctx.outPath(kMotionJson), motionFileJson(scene, actor, trajectory.fps, motion->frames,
                                                                   legMotionStatsJson(motion->stats),
                                                                   walkMetricsJson(motion->walk), facings)));
    ctx.notes.push_back(statsNote(actor.name, motion->stats));
    ctx.notes.push_back(actor.name + " " + walkMetricsLine(motion->walk));
    return Status::ok();
  }
};

}  // namespace

std::unique_ptr<Stage> makeLegsStage() { return std::make_unique<LegsStage>(); }

}  // namespace sp
