#include "formats/trajectory_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "pipeline/input_limits.h"

namespace sp {

using json = nlohmann::json;

namespace {

json statsJson(const TrajectoryStats& s) {
  return {{"path_length_before", s.pathLengthBefore}, {"path_length_after", s.pathLengthAfter},
          {"pelvis_jerk_before", s.pelvisJerkBefore}, {"pelvis_jerk_after", s.pelvisJerkAfter},
          {"swing_followed_share", s.swingFollowedShare}, {"smoothing", s.smoothing}};
}

json frameJson(const TrajectoryFrame& f) {
  return {{"t", f.t}, {"q", f.q}, {"swing", f.swing}, {"followed", f.followed}, {"facing", f.facing}};
}

}  // namespace

std::string trajectoryToJson(const Trajectory& t) {
  std::string out = "{\"format\": " + json(kTrajectoryFormat).dump() + ", \"actor\": " + json(t.actor).dump() +
                    ", \"fps\": " + json(t.fps).dump() + ",\n \"groups\": " + json(t.groups).dump() +
                    ",\n \"frames\": [";
  for (size_t i = 0; i < t.frames.size(); ++i) out += (i ? ",\n  " : "\n  ") + frameJson(t.frames[i]).dump();
  out += "\n ],\n \"stats\": " + statsJson(t.stats).dump() + "}\n";
  return out;
}

std::string trajectoryFilePath(int actorIndex, const std::string& actorName) {
  return actorIndex == 0 ? std::string(kTrajectoryFile) : "trajectory-" + actorName + ".json";
}

StatusOr<Trajectory> trajectoryFromJson(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Status::ioError("trajectory: not JSON");
  try {  // every type mismatch (a number where a string belongs) lands here
    if (!j.contains("format") || j.at("format") != kTrajectoryFormat)
      return Status::ioError(std::string("trajectory: format is not ") + kTrajectoryFormat);
    Trajectory t;
    t.actor = j.at("actor").get<std::string>();
    t.fps = j.at("fps").get<double>();
    if (!std::isfinite(t.fps) || t.fps <= 0) return Status::ioError("trajectory: fps is not a positive number");
    t.groups = j.at("groups").get<std::vector<std::string>>();
    const json& frames = j.at("frames");
    if (!frames.is_array()) return Status::ioError("trajectory: frames is not a list");
    if (frames.size() > kMaxFilmFrames)
      return Status::ioError("trajectory: " + std::to_string(frames.size()) + " frames; the limit is " +
                             std::to_string(kMaxFilmFrames));
    for (auto& f : frames) {
      TrajectoryFrame frame;
      frame.t = f.at("t").get<double>();
      const json& q = f.at("q");
      if (!q.is_array() || q.size() != frame.q.size()) return Status::ioError("trajectory: a frame's q does not have 12 values");
      frame.q = q.get<Configuration>();
      bool finite = std::isfinite(frame.t);
      for (double v : frame.q) finite = finite && std::isfinite(v);
      if (!finite) return Status::ioError("trajectory: a frame holds a number that is not finite");
      frame.swing = f.at("swing").get<std::vector<std::string>>();
      frame.followed = f.at("followed").get<bool>();
      frame.facing = f.value("facing", 1);
      if (frame.facing != 1 && frame.facing != -1) return Status::ioError("trajectory: a frame's facing is not 1 or -1");
      if (frame.swing.size() != t.groups.size()) return Status::ioError("trajectory: a frame's swing has the wrong size");
      t.frames.push_back(std::move(frame));
    }
    const json& s = j.at("stats");
    t.stats.pathLengthBefore = s.at("path_length_before").get<double>();
    t.stats.pathLengthAfter = s.at("path_length_after").get<double>();
    t.stats.pelvisJerkBefore = s.at("pelvis_jerk_before").get<double>();
    t.stats.pelvisJerkAfter = s.at("pelvis_jerk_after").get<double>();
    t.stats.swingFollowedShare = s.at("swing_followed_share").get<double>();
    t.stats.smoothing = s.value("smoothing", std::vector<std::string>{});
    return t;
  } catch (const json::exception& e) {
    return Status::ioError(std::string("trajectory: ") + e.what());
  }
}

}  // namespace sp
