#include "formats/motion_file.h"

#include <algorithm>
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

// One actor's entry from its JSON value; `what` names it in messages.
StatusOr<MotionActor> actorFromValue(const json& entry, const std::string& what) {
  if (!entry.is_object()) return Status::badInput(what + ": an actor's entry is not an object");
  MotionActor motion;
  try {  // every type mismatch (a number where a string belongs) lands here
    motion.actor = entry.at("actor").get<std::string>();
    motion.layer = entry.value("layer", std::string());
    const json& frames = entry.at("frames");
    if (!frames.is_array()) return Status::badInput(what + ": frames is not a list");
    if (frames.size() > kMaxFilmFrames)
      return Status::badInput(what + ": " + std::to_string(frames.size()) + " frames; the limit is " +
                              std::to_string(kMaxFilmFrames));
    for (const json& frame : frames) {
      TimedConfiguration f;
      f.t = frame.at("t").get<double>();
      const json& q = frame.at("q");
      if (!q.is_array() || q.size() != static_cast<size_t>(kDof))
        return Status::badInput(what + ": a frame's q does not have 12 values");
      for (int i = 0; i < kDof; ++i) f.q[i] = q[static_cast<size_t>(i)].get<double>();
      bool finite = std::isfinite(f.t);
      for (double v : f.q) finite = finite && std::isfinite(v);
      if (!finite) return Status::badInput(what + ": a frame holds a number that is not finite");
      if (!motion.frames.empty() && !(f.t > motion.frames.back().t))
        return Status::badInput(what + ": frame times do not increase");
      const int facing = frame.value("facing", 1);
      if (facing != 1 && facing != -1) return Status::badInput(what + ": a frame's facing is not 1 or -1");
      std::map<std::string, double> dangling;
      if (frame.contains("dangling"))
        for (auto& [name, value] : frame.at("dangling").items()) {
          const double angle = value.get<double>();
          if (!std::isfinite(angle)) return Status::badInput(what + ": a dangling angle is not finite");
          dangling[name] = angle;
        }
      motion.frames.push_back(f);
      motion.facings.push_back(facing);
      motion.dangling.push_back(std::move(dangling));
    }
    const json walk = entry.value("walk", json::object());
    if (walk.is_object())
      for (auto& [key, value] : walk.items())
        if (value.is_number()) motion.walk[key] = value.get<double>();
  } catch (const json::exception& e) {
    return Status::badInput(what + ": " + e.what());
  }
  return motion;
}

}  // namespace

std::string motionActorJson(const Scene& scene, const Actor& actor, const std::vector<TimedConfiguration>& motionFrames,
                            const json& stats, const json& walk, const std::vector<int>& facings,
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
  json entry = {{"actor", actor.name}, {"layer", actor.layer}, {"frames", frames},
                {"obstacles", obstacles}, {"stats", stats},   {"walk", walk}};
  return entry.dump();
}

std::string motionFileJson(double fps, const std::vector<std::string>& actorEntries) {
  // The keys in the order nlohmann's dump sorts them, so the text is what dumping the whole
  // object would give, without parsing the (large) entries again.
  std::string text = "{\"actors\":[";
  for (size_t a = 0; a < actorEntries.size(); ++a) text += (a ? "," : "") + actorEntries[a];
  text += "],\"format\":" + json(kMotionFormat).dump() + ",\"fps\":" + json(fps).dump() + "}\n";
  return text;
}

Configuration MotionActor::poseAt(double t, int* facing) const {
  if (frames.empty()) return Configuration{};
  auto after = std::lower_bound(frames.begin(), frames.end(), t,
                                [](const TimedConfiguration& f, double time) { return f.t < time; });
  size_t j = static_cast<size_t>(after - frames.begin());
  auto facingOf = [&](size_t i) { return i < facings.size() ? facings[i] : 1; };
  if (j == 0 || j == frames.size()) {
    const size_t i = j == 0 ? 0 : frames.size() - 1;
    if (facing) *facing = facingOf(i);
    return frames[i].q;
  }
  const TimedConfiguration &a = frames[j - 1], &b = frames[j];
  const double s = (t - a.t) / (b.t - a.t);
  if (facing) *facing = facingOf(s < 0.5 ? j - 1 : j);
  if (s >= 1) return b.q;
  Configuration q;
  for (int i = 0; i < kDof; ++i) q[i] = a.q[i] + s * (b.q[i] - a.q[i]);
  return q;
}

std::map<std::string, double> MotionActor::danglingAt(double t) const {
  if (frames.empty() || dangling.empty()) return {};
  auto after = std::lower_bound(frames.begin(), frames.end(), t,
                                [](const TimedConfiguration& f, double time) { return f.t < time; });
  size_t j = static_cast<size_t>(after - frames.begin());
  if (j >= frames.size()) j = frames.size() - 1;
  if (j > 0 && t - frames[j - 1].t < frames[j].t - t) --j;
  return j < dangling.size() ? dangling[j] : std::map<std::string, double>{};
}

const MotionActor* MotionFile::find(const std::string& name) const {
  for (const MotionActor& a : actors)
    if (a.actor == name) return &a;
  return nullptr;
}

StatusOr<MotionFile> motionFileFromJson(const std::string& text) {
  json file = json::parse(text, nullptr, false);
  if (file.is_discarded() || !file.is_object()) return Status::badInput("motion.json: not a JSON object");
  MotionFile motion;
  try {
    if (!file.contains("format") || file.at("format") != kMotionFormat)
      return Status::badInput("motion.json: format is not " + std::string(kMotionFormat));
    motion.fps = file.at("fps").get<double>();
    if (!std::isfinite(motion.fps) || motion.fps <= 0) return Status::badInput("motion.json: fps is not a positive number");
    const json& actors = file.at("actors");
    if (!actors.is_array() || actors.empty()) return Status::badInput("motion.json: actors is not a non-empty list");
    for (const json& entry : actors) {
      auto actor = actorFromValue(entry, "motion.json");
      if (!actor.isOk()) return actor.status();
      motion.actors.push_back(std::move(*actor));
    }
  } catch (const json::exception& e) {
    return Status::badInput(std::string("motion.json: ") + e.what());
  }
  return motion;
}

StatusOr<MotionActor> motionActorFromJson(const std::string& text, const std::string& what) {
  json entry = json::parse(text, nullptr, false);
  if (entry.is_discarded()) return Status::badInput(what + ": not JSON");
  return actorFromValue(entry, what);
}

}  // namespace sp
