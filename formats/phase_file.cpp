#include "formats/phase_file.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace sp {

using json = nlohmann::json;

std::string phaseFilePath(int actorIndex, const std::string& actorName, int phase) {
  char name[32];
  std::snprintf(name, sizeof name, "phase-%02d.json", phase);
  return std::string("primary/") + (actorIndex == 0 ? "" : actorName + "-") + name;
}

std::string phaseFileJson(const PhaseInfo& info, const PhasePlan& plan) {
  json j;
  j["format"] = "shadowplay-primary-phase/1";
  j["actor"] = info.actor;
  j["phase"] = info.phase;
  j["keyframes"] = {info.fromKeyFrame, info.toKeyFrame};
  j["times"] = {info.t0, info.t1};
  j["planner"] = info.planner;
  j["groups"] = info.groups;
  json waypoints = json::array();
  for (auto& w : plan.waypoints) {
    json swing = json::array();
    for (bool f : w.swingForward) swing.push_back(f ? "forward" : "back");
    waypoints.push_back({{"q", w.q}, {"swing", swing}});
  }
  j["waypoints"] = waypoints;
  json attempts = json::array();
  long taken = 0, refused = 0;
  for (auto& a : plan.attempts) {
    attempts.push_back({{"attempt", a.attempt}, {"seed", a.seed}, {"budget", a.budget},
                        {"iterations", a.iterations}, {"start_tree", a.startTree}, {"goal_tree", a.goalTree},
                        {"collision_checks", a.collisionChecks}, {"bias_taken", a.biasTaken},
                        {"bias_refused", a.biasRefused}, {"solved", a.solved}});
    taken += a.biasTaken;
    refused += a.biasRefused;
  }
  const AttemptRecord& last = plan.attempts.back();
  j["stats"] = {{"iterations", plan.iterations()},
                {"start_tree", last.startTree},
                {"goal_tree", last.goalTree},
                {"collision_checks", plan.collisionChecks()},
                {"bias_taken", taken},
                {"bias_refused", refused},
                {"attempts", attempts},
                {"waypoints", plan.waypoints.size()},
                {"path_length", configurationPathLength(plan.waypoints)},
                {"pelvis_path_length_m", pelvisPathLength(plan.waypoints)},
                {"time", "wall time is in the build log (build.log) and primary/timings.json"}};
  return j.dump(1) + "\n";
}

StatusOr<std::vector<Waypoint>> readPhaseWaypoints(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.contains("waypoints")) return Status::ioError("not a primary phase file");
  std::vector<Waypoint> out;
  for (auto& w : j["waypoints"]) {
    Waypoint p;
    p.q = w.at("q").get<Configuration>();
    for (auto& s : w.at("swing")) p.swingForward.push_back(s.get<std::string>() == "forward");
    out.push_back(std::move(p));
  }
  return out;
}

StatusOr<PhaseSummary> readPhaseSummary(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Status::ioError("not a primary phase file");
  PhaseSummary summary;
  summary.actor = j.value("actor", "");
  summary.phase = j.value("phase", 0);
  summary.planner = j.value("planner", "");
  const json stats = j.value("stats", json::object());
  for (auto& [name, value] : stats.items())
    if (value.is_number()) summary.stats[name] = value.get<double>();
  return summary;
}

std::string planIndexJson(const PlanIndex& index) {
  json actors = json::array();
  for (const PlanIndex::ActorPhases& actor : index.actors) {
    json phases = json::array();
    for (const PlanIndex::Phase& p : actor.phases) phases.push_back({{"file", p.file}, {"t0", p.t0}, {"t1", p.t1}});
    actors.push_back({{"name", actor.name}, {"phases", phases}});
  }
  json j = {{"format", "shadowplay-primary/1"}, {"planner", index.planner}, {"actors", actors}};
  return j.dump(1) + "\n";
}

StatusOr<PlanIndex> planIndexFromJson(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Status::ioError(std::string(kPlanIndexJson) + " is not valid JSON");
  PlanIndex index;
  index.planner = j.value("planner", "");
  const json actors = j.value("actors", json::array());
  for (auto& actor : actors) {
    PlanIndex::ActorPhases entry;
    entry.name = actor.value("name", "");
    const json phases = actor.value("phases", json::array());
    for (auto& phase : phases)
      entry.phases.push_back({phase.value("file", ""), phase.value("t0", 0.0), phase.value("t1", 0.0)});
    index.actors.push_back(std::move(entry));
  }
  return index;
}

}  // namespace sp
