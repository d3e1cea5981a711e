#include "stages/legs/legs_stage.h"

#include <nlohmann/json.hpp>

#include "formats/motion_file.h"
#include "formats/scene_file.h"
#include "formats/trajectory_file.h"
#include "pipeline/hash.h"
#include "pipeline/interrupt.h"

namespace sp {

using json = nlohmann::json;

LegMotionSettings legsStageSettings() {
  LegMotionSettings settings;
  settings.stop = [] { return interruptRequested(); };
  return settings;
}

namespace {

// Canonical text of the settings, for the key.
std::string settingsText(const LegMotionSettings& s) {
  return json{{"internal_step", s.internalStep},
              {"contact_every", s.contactEvery},
              {"grid_step", s.search.gridStep},
              {"max_depth", s.search.maxDepth},
              {"stop_at_contact", s.stopAtContact},
              {"high_riser_steps", s.highRiserSteps},
              {"riser_hop", {s.riserHop, s.riserHopRamp, s.riserHopSettle}},
              {"gravity", {s.gravity.x(), s.gravity.y()}},
              {"foot_contact", s.footContact},
              {"soft_zone", s.softZone},
              {"soft_stiffness", s.softStiffness},
              {"key_blend", s.keyBlend},
              {"swing_smoothing", {s.swingSmoothing, s.swingSmoothingTap}},
              {"swing_fairing", {s.fairing.pull, s.fairing.longest, s.fairing.heldSides, s.fairing.holdRounds,
                                 s.fairing.harder, s.fairing.shares, s.fairing.clearBisections, s.fairing.clearMargin,
                                 s.fairing.releasePull}},
              {"stance", {s.stance.reachMargin, s.stance.reachBand, s.stance.footSpan, s.stance.keyBlend,
                          s.stance.smoothTime, s.stance.lowSlack, s.stance.slopeTilt, s.stance.riserRiseFrom,
                          s.stance.riserRiseTo}},
              {"turn_ease", s.turnEase}}
      .dump();
}

class LegsStage : public Stage {
 public:
  explicit LegsStage(StageRunsSource runs) : runs_(runs) {}
  std::string name() const override { return "legs"; }
  std::string codeVersion() const override { return kLegsCodeVersion; }
  std::vector<std::string> dependsOn() const override { return {"secondary"}; }

  // Every actor's parts, prefixed by its name (the first actor's bare, as before).
  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto scene = readSceneJsonValue(ctx, "legs");
    if (!scene.isOk()) return scene.status();
    return perActorKeyParts(*scene, [&](size_t a) { return legsActorKeyParts(ctx, *scene, a); });
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    std::vector<std::string> files{kMotionJson};
    auto scene = readSceneJsonValue(ctx, "legs");
    if (!scene.isOk()) return files;
    for (const json& actor : (*scene)["actors"]) files.push_back(legsUnitPath(actor["name"].get<std::string>()));
    return files;
  }

  Status run(StageContext& ctx) override { return runs_().legs(ctx); }

 private:
  StageRunsSource runs_;
};

}  // namespace

std::unique_ptr<Stage> makeLegsStage(StageRunsSource runs) { return std::make_unique<LegsStage>(runs); }

// One actor's unit file: its entry of motion.json.
std::string legsUnitPath(const std::string& actor) { return "legs/" + actor + ".json"; }

// The parts of the key of actor `a`: its trajectory, what of the scene its legs read.
StatusOr<KeyParts> legsActorKeyParts(StageContext& ctx, const json& scene, size_t a) {
  const json& actor = scene["actors"][a];
  const std::string name = actor["name"].get<std::string>();
  const std::string file = trajectoryFilePath(static_cast<int>(a), name);
  auto text = ctx.fs.readFile(ctx.outPath(file));
  if (!text.isOk()) return text.status();
  const std::string layer = actor["layer"].get<std::string>();
  json obstacles = json::array();
  for (const json& o : scene["objects"])
    if (o["layer"] == layer) obstacles.push_back(o);
  return KeyParts{{file, sha256Hex(*text)},
                  {"puppet", sha256Hex(actor["puppet"].dump())},
                  {"layer", layer},
                  {"obstacles", sha256Hex(obstacles.dump())},
                  {"keyframes", sha256Hex(actor["keyframes"].dump())},
                  {"stance", actor.value("stance", std::string("ground"))},
                  {"avoid", actor.value("avoid", json::array()).dump()},
                  {"settings", settingsText(legsStageSettings())}};
}

}  // namespace sp
