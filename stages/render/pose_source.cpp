#include "stages/render/pose_source.h"

#include <algorithm>
#include <cmath>

#include "motion/facing.h"
#include "pipeline/kinematics.h"

namespace sp {

namespace {

// Key frames with every entry filled: free entries carry the previous key frame's value.
std::vector<Configuration> completedKeyFrames(const Actor& actor) {
  std::vector<Configuration> filled;
  Configuration previous = restConfiguration(actor.puppet, 0, 0);
  for (const KeyFrame& key : actor.keyframes) {
    Configuration q = previous;
    for (int i = 0; i < kDof; ++i)
      if (key.q[i]) q[i] = *key.q[i];
    filled.push_back(q);
    previous = q;
  }
  return filled;
}

// The actor's configuration at time t: linear between the surrounding key frames.
Configuration poseAt(const Actor& actor, const std::vector<Configuration>& keys, double t) {
  if (keys.empty()) return restConfiguration(actor.puppet, 0, 0);
  if (t <= actor.keyframes.front().time) return keys.front();
  for (size_t k = 1; k < keys.size(); ++k) {
    double t0 = actor.keyframes[k - 1].time, t1 = actor.keyframes[k].time;
    if (t > t1) continue;
    double s = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    Configuration q;
    for (int i = 0; i < kDof; ++i) q[i] = keys[k - 1][i] + s * (keys[k][i] - keys[k - 1][i]);
    return q;
  }
  return keys.back();
}

// The angles of the puppet's dangling parts, in its order, from angles by name (rest if unnamed).
std::vector<double> danglingAngles(const Puppet& puppet, const std::map<std::string, double>& byName) {
  std::vector<double> angles;
  for (const ExtraPart& part : puppet.dangling) {
    auto it = byName.find(part.part.name);
    angles.push_back(it != byName.end() ? it->second : part.angle);
  }
  return angles;
}

}  // namespace

std::vector<FramePoses> poseSource(const Scene& scene) {
  double duration = 0;
  for (const Actor& actor : scene.actors)
    if (!actor.keyframes.empty()) duration = std::max(duration, actor.keyframes.back().time);
  double fps = scene.screen.fps > 0 ? scene.screen.fps : 25;
  long count = static_cast<long>(std::floor(duration * fps + 1e-9)) + 1;

  std::vector<std::vector<Configuration>> keys;
  std::vector<std::vector<int>> keyFacings;
  for (const Actor& actor : scene.actors) keys.push_back(completedKeyFrames(actor)), keyFacings.push_back(keyFrameFacings(actor));
  std::vector<FramePoses> frames(static_cast<size_t>(count));
  for (long i = 0; i < count; ++i) {
    FramePoses& frame = frames[static_cast<size_t>(i)];
    frame.time = static_cast<double>(i) / fps;
    for (size_t a = 0; a < scene.actors.size(); ++a) {
      frame.actors.push_back(poseAt(scene.actors[a], keys[a], frame.time));
      frame.facings.push_back(facingAtTime(scene.actors[a], keyFacings[a], frame.time));
    }
  }
  return frames;
}

std::vector<FramePoses> posesFromMotion(const Scene& scene, const MotionFile& motion) {
  std::vector<std::vector<Configuration>> keys;
  std::vector<std::vector<int>> keyFacings;
  std::vector<const MotionActor*> moved;
  for (const Actor& a : scene.actors) {
    keys.push_back(completedKeyFrames(a)), keyFacings.push_back(keyFrameFacings(a));
    moved.push_back(motion.find(a.name));
  }
  // The time line: the frames of the motion that ends last (the first such in scene order).
  const MotionActor* clock = nullptr;
  for (const MotionActor& m : motion.actors)
    if (!m.frames.empty() && (!clock || m.frames.back().t > clock->frames.back().t + 1e-9)) clock = &m;
  std::vector<FramePoses> frames;
  if (!clock) return frames;
  // Frames before the clock actor's first: the film starts at t = 0 (at the fps's grid).
  std::vector<double> times;
  const double fps = motion.fps;
  for (long i = 0; static_cast<double>(i) / fps < clock->frames.front().t - 1e-9; ++i)
    times.push_back(static_cast<double>(i) / fps);
  for (const TimedConfiguration& f : clock->frames) times.push_back(f.t);
  frames.reserve(times.size());
  for (double t : times) {
    FramePoses frame;
    frame.time = t;
    for (size_t a = 0; a < scene.actors.size(); ++a) {
      if (moved[a]) {
        int facing = 1;
        frame.actors.push_back(moved[a]->poseAt(t, &facing));
        frame.facings.push_back(facing);
        frame.dangling.push_back(danglingAngles(scene.actors[a].puppet, moved[a]->danglingAt(t)));
      } else {
        frame.actors.push_back(poseAt(scene.actors[a], keys[a], t));
        frame.facings.push_back(facingAtTime(scene.actors[a], keyFacings[a], t));
        frame.dangling.push_back({});
      }
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace sp
