#include "formats/motion_file.h"

#include <cmath>

#include "pipeline/input_limits.h"
#include "pipeline/kinematics.h"

namespace sp {

using json = nlohmann::json;

namespace {

json pointsJson(const Polygon& polygon) {
  json points = json::array();
  for (const Eigen::Vector2d& p : polygon) points.push_back({p.x(), p.y()});
  return points;
}

// The outlines of the puppet's props and dangling parts (at the frame's angles, else their rest).
void addExtraParts(const Puppet& puppet, const Configuration& q, int facing, const std::map<std::string, double>* angles,
                   json& parts) {
  if (puppet.props.empty() && puppet.dangling.empty()) return;
  const auto frames = Kinematics(puppet).jointFrames(q, facing);
  for (const ExtraPart& prop : puppet.props)
    parts[prop.part.name] = pointsJson(extraPartOutline(prop, extraPartFrame(frames, prop, prop.angle)));
  for (const ExtraPart& part : puppet.dangling) {
    double angle = part.angle;
    if (angles && angles->count(part.part.name)) angle = angles->at(part.part.name);
    parts[part.part.name] = pointsJson(extraPartOutline(part, extraPartFrame(frames, part, angle)));
  }
}

}  // namespace

std::string motionFileJson(const Scene& scene, const Actor& actor, double fps,
                           const std::vector<TimedConfiguration>& motionFrames, const json& stats,
                           const json& walk, const std::vector<int>& facings,
                           const std::vector<std::map<std::string, double>>& dangling) {
  const Kinematics kinematics(actor.puppet);
  json frames = json::array();
  for (size_t i = 0; i < motionFrames.size(); ++i) {
    const TimedConfiguration& frame = motionFrames[i];
    const int facing = i < facings.size() && facings[i] < 0 ? -1 : 1;
    json parts = json::object();
    const std::vector<Polygon> outlines = kinematics.worldOutlines(frame.q, facing);
    for (const Joint& joint : actor.puppet.joints)
      parts[joint.part.name.empty() ? joint.name : joint.part.name] = pointsJson(outlines[static_cast<size_t>(joint.id - 1)]);
    addExtraParts(actor.puppet, frame.q, facing, i < dangling.size() ? &dangling[i] : nullptr, parts);
    frames.push_back({{"t", frame.t}, {"q", frame.q}, {"facing", facing}, {"parts", parts}});
    if (!actor.puppet.dangling.empty() && i < dangling.size()) frames.back()["dangling"] = dangling[i];
  }
  json obstacles = json::array();
  for (const SceneObject& object : scene.objects) {
    if (object.layer != actor.layer) continue;
    json outlines = json::array();
    for (const Polygon& outline : object.outlines) outlines.push_back(pointsJson(outline));
    obstacles.push_back({{"name", object.name}, {"outlines", outlines}});
  }
  json file = {{"format", kMotionFormat}, {"actor", actor.name}, {"layer", actor.layer}, {"fps", fps},
               {"frames", frames},       {"obstacles", obstacles}, {"stats", stats},
               {"walk", walk}};
  return file.dump() + "\n";
}

StatusOr<MotionFile> motionFileFromJson(const std::string& text) {
  json file = json::parse(text, nullptr, false);
  if (file.is_discarded() || !file.is_object()) return Status::badInput("motion.json: not a JSON object");
  MotionFile motion;
  try {  // every type mismatch (a number where a string belongs) lands here
    if (!file.contains("format") || file.at("format") != kMotionFormat)
      return Status::badInput("motion.json: format is not " + std::string(kMotionFormat));
    motion.actor = file.at("actor").get<std::string>();
    motion.fps = file.at("fps").get<double>();
    if (!std::isfinite(motion.fps) || motion.fps <= 0) return Status::badInput("motion.json: fps is not a positive number");
    const json& frames = file.at("frames");
    if (!frames.is_array()) return Status::badInput("motion.json: frames is not a list");
    if (frames.size() > kMaxFilmFrames)
      return Status::badInput("motion.json: " + std::to_string(frames.size()) + " frames; the limit is " +
                              std::to_string(kMaxFilmFrames));
    for (const json& frame : frames) {
      TimedConfiguration f;
      f.t = frame.at("t").get<double>();
      const json& q = frame.at("q");
      if (!q.is_array() || q.size() != static_cast<size_t>(kDof))
        return Status::badInput("motion.json: a frame's q does not have 12 values");
      for (int i = 0; i < kDof; ++i) f.q[i] = q[static_cast<size_t>(i)].get<double>();
      bool finite = std::isfinite(f.t);
      for (double v : f.q) finite = finite && std::isfinite(v);
      if (!finite) return Status::badInput("motion.json: a frame holds a number that is not finite");
      const int facing = frame.value("facing", 1);
      if (facing != 1 && facing != -1) return Status::badInput("motion.json: a frame's facing is not 1 or -1");
      std::map<std::string, double> dangling;
      if (frame.contains("dangling"))
        for (auto& [name, value] : frame.at("dangling").items()) {
          const double angle = value.get<double>();
          if (!std::isfinite(angle)) return Status::badInput("motion.json: a dangling angle is not finite");
          dangling[name] = angle;
        }
      motion.frames.push_back(f);
      motion.facings.push_back(facing);
      motion.dangling.push_back(std::move(dangling));
    }
    const json walk = file.value("walk", json::object());
    if (walk.is_object())
      for (auto& [key, value] : walk.items())
        if (value.is_number()) motion.walk[key] = value.get<double>();
  } catch (const json::exception& e) {
    return Status::badInput(std::string("motion.json: ") + e.what());
  }
  return motion;
}

}  // namespace sp
