#include "stages/primary/phase_file.h"

#include <nlohmann/json.hpp>

namespace sp {

using json = nlohmann::json;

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

}  // namespace sp
