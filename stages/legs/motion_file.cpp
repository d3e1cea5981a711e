#include "stages/legs/motion_file.h"

#include <nlohmann/json.hpp>

#include "pipeline/kinematics.h"

namespace sp {

using json = nlohmann::json;

namespace {

json pointsJson(const Polygon& polygon) {
  json points = json::array();
  for (const Eigen::Vector2d& p : polygon) points.push_back({p.x(), p.y()});
  return points;
}

json statsJson(const LegMotionStats& s) {
  return {{"frames", s.frames},
          {"frames_corrected", s.framesCorrected},
          {"searches", s.searches},
          {"searches_found", s.searchesFound},
          {"mean_bfs_depth", s.meanBfsDepth},
          {"max_bfs_depth", s.maxBfsDepth},
          {"collision_checks", s.collisionChecks},
          {"frames_without_free_pose", s.framesWithoutFreePose},
          {"frames_with_leg_contact", s.framesWithLegContact},
          {"footfalls", s.footfalls},
          {"liftoffs", s.liftoffs},
          {"frames_grounded", s.stance.framesGrounded},
          {"frames_held_by_body", s.stance.framesHeldByBody}};
}

json walkJson(const WalkMetrics& m) {
  return {{"frames", m.frames},
          {"moving_frames", m.movingFrames},
          {"lower_foot_on_surface", m.lowerFootOnSurface},
          {"lower_foot_clearance_p95", m.lowerFootClearanceP95},
          {"planted_slip_p95", m.plantedSlipP95},
          {"thigh_correlation", m.thighCorrelation},
          {"near_thigh_range", m.nearThighRange},
          {"leg_second_difference_p99", m.legSecondDifferenceP99},
          {"pelvis_step_ratio_p99", m.pelvisStepRatioP99}};
}

}  // namespace

std::string motionFileJson(const Scene& scene, const Actor& actor, double fps, const LegMotion& motion) {
  const Kinematics kinematics(actor.puppet);
  json frames = json::array();
  for (const TimedConfiguration& frame : motion.frames) {
    json parts = json::object();
    const std::vector<Polygon> outlines = kinematics.worldOutlines(frame.q);
    for (const Joint& joint : actor.puppet.joints)
      parts[joint.part.name.empty() ? joint.name : joint.part.name] = pointsJson(outlines[static_cast<size_t>(joint.id - 1)]);
    frames.push_back({{"t", frame.t}, {"q", frame.q}, {"parts", parts}});
  }
  json obstacles = json::array();
  for (const SceneObject& object : scene.objects) {
    if (object.layer != actor.layer) continue;
    json outlines = json::array();
    for (const Polygon& outline : object.outlines) outlines.push_back(pointsJson(outline));
    obstacles.push_back({{"name", object.name}, {"outlines", outlines}});
  }
  json file = {{"format", kMotionFormat}, {"actor", actor.name}, {"layer", actor.layer}, {"fps", fps},
               {"frames", frames},       {"obstacles", obstacles}, {"stats", statsJson(motion.stats)}, {"walk", walkJson(motion.walk)}};
  return file.dump() + "\n";
}

StatusOr<MotionFile> motionFileFromJson(const std::string& text) {
  json file = json::parse(text, nullptr, false);
  if (file.is_discarded() || !file.is_object()) return Status::badInput("motion.json: not a JSON object");
  if (file.value("format", "") != kMotionFormat)
    return Status::badInput("motion.json: format is not " + std::string(kMotionFormat));
  MotionFile motion;
  try {
    motion.actor = file.at("actor").get<std::string>();
    motion.fps = file.at("fps").get<double>();
    for (const json& frame : file.at("frames")) {
      TimedConfiguration f;
      f.t = frame.at("t").get<double>();
      const json& q = frame.at("q");
      if (!q.is_array() || q.size() != static_cast<size_t>(kDof))
        return Status::badInput("motion.json: a frame's q does not have 12 values");
      for (int i = 0; i < kDof; ++i) f.q[i] = q[static_cast<size_t>(i)].get<double>();
      motion.frames.push_back(f);
    }
  } catch (const json::exception& e) {
    return Status::badInput(std::string("motion.json: ") + e.what());
  }
  return motion;
}

}  // namespace sp
