#include "formats/motion_file.h"

#include "pipeline/kinematics.h"

namespace sp {

using json = nlohmann::json;

namespace {

json pointsJson(const Polygon& polygon) {
  json points = json::array();
  for (const Eigen::Vector2d& p : polygon) points.push_back({p.x(), p.y()});
  return points;
}

}  // namespace

std::string motionFileJson(const Scene& scene, const Actor& actor, double fps,
                           const std::vector<TimedConfiguration>& motionFrames, const json& stats) {
  const Kinematics kinematics(actor.puppet);
  json frames = json::array();
  for (const TimedConfiguration& frame : motionFrames) {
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
               {"frames", frames},       {"obstacles", obstacles}, {"stats", stats}};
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
