#include "stages/secondary/secondary_motion.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>

#include "motion/facing.h"
#include "motion/seeded_sampler.h"
#include "stages/secondary/corner_snapping.h"
#include "stages/secondary/frame_retiming.h"
#include "stages/secondary/motion_check.h"
#include "stages/secondary/path_repair.h"
#include "stages/secondary/path_smoothing.h"
#include "stages/secondary/path_timing.h"
#include "stages/secondary/swing_along_path.h"

namespace sp {

double pelvisJerkRms(const std::vector<Configuration>& frames, double fps) {
  if (frames.size() < 4) return 0;
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i + 3 < frames.size(); ++i) {
    double jx = frames[i + 3][0] - 3 * frames[i + 2][0] + 3 * frames[i + 1][0] - frames[i][0];
    double jy = frames[i + 3][1] - 3 * frames[i + 2][1] + 3 * frames[i + 1][1] - frames[i][1];
    sum += (jx * jx + jy * jy) * std::pow(fps, 6);
    ++count;
  }
  return std::sqrt(sum / static_cast<double>(count));
}

double pelvisTrackLength(const std::vector<Configuration>& frames) {
  double length = 0;
  for (size_t i = 1; i < frames.size(); ++i)
    length += std::hypot(frames[i][0] - frames[i - 1][0], frames[i][1] - frames[i - 1][1]);
  return length;
}

namespace {

// Frame times inside phase k: [t0, t1), the last phase's [t0, t1].
std::vector<double> phaseTimes(const std::vector<double>& times, double t0, double t1, bool last) {
  std::vector<double> out;
  for (double t : times)
    if (t >= t0 && (t < t1 || (last && t == t1))) out.push_back(t);
  return out;
}

std::vector<Configuration> configurationsOf(const std::vector<Waypoint>& waypoints) {
  std::vector<Configuration> out;
  for (auto& w : waypoints) out.push_back(w.q);
  return out;
}

std::string faultMessage(const Actor& actor, size_t phase, double t, const std::string& why,
                         const std::optional<MotionFault>& pathFault) {
  std::ostringstream m;
  m << "secondary: phase " << phase + 1 << " of actor '" << actor.name << "': ";
  if (pathFault)
    m << "the planner's own path touches an obstacle between the poses the planner checked, between its waypoints "
      << pathFault->frame << " and " << pathFault->frame + 1 << " (" << pathFault->why << "); hint: lower planner.step";
  else
    m << "the phase's frames are too few to follow the planner's path through a tight spot near t = " << t << " s ("
      << why << "), even where they are given more time; hint: give the phase more time (a later key frame) or raise "
      << "screen.fps";
  return m.str();
}

// Frames evenly spaced at 1/fps (the appended last key frame left out when it is off the grid).
std::vector<Configuration> evenFrames(const std::vector<Configuration>& frames, const std::vector<double>& times,
                                      double fps) {
  std::vector<Configuration> out = frames;
  if (times.size() >= 2 && std::abs((times.back() - times[times.size() - 2]) * fps - 1) > 1e-6) out.pop_back();
  return out;
}

}  // namespace

StatusOr<Trajectory> planSecondaryMotion(const SecondaryRequest& request) {
  const Scene& scene = *request.scene;
  if (request.actor >= scene.actors.size()) return Status::badInput("secondary: the scene has no actor to move");
  const Actor& actor = scene.actors[request.actor];
  if (request.phases.size() + 1 != actor.keyframes.size())
    return Status::ioError("secondary: the primary plan's phases do not match the scene's key frames");
  auto easing = easingFromName(scene.timing.easing);
  if (!easing.isOk()) return easing.status();
  const double fps = scene.screen.fps;
  if (!(fps > 0)) return Status::badInput("secondary: screen fps must be positive");

  // Each phase moves in the facing of its first key frame (the puppet turns at key frames).
  const std::vector<int> facings = keyFrameFacings(actor);
  CollisionWorld world(scene, actor.layer, actor.puppet);
  ConfigurationValidator validator(world, scene.screen.size);
  std::unique_ptr<CollisionWorld> leftWorld;
  std::unique_ptr<ConfigurationValidator> leftValidator;
  if (anyFacingLeft(facings)) {
    leftWorld = std::make_unique<CollisionWorld>(scene, actor.layer, actor.puppet, kFacingLeft);
    leftValidator = std::make_unique<ConfigurationValidator>(*leftWorld, scene.screen.size);
  }
  auto validatorOf = [&](int facing) -> const ConfigurationValidator& {
    return facing < 0 && leftValidator ? *leftValidator : validator;
  };
  PoseInterpolator interpolator(actor.puppet);
  std::vector<double> keyTimes;
  for (auto& k : actor.keyframes) keyTimes.push_back(k.time);
  const std::vector<double> times = frameTimes(keyTimes, fps);
  std::vector<int> frameFacings;
  std::vector<const ConfigurationValidator*> frameValidators;
  for (double t : times) {
    frameFacings.push_back(facingAtTime(actor, facings, t));
    frameValidators.push_back(&validatorOf(frameFacings.back()));
  }

  Trajectory out;
  out.actor = actor.name;
  out.fps = fps;
  const MotionPattern& pattern = scene.patternOf(actor);
  if (pattern.enabled)
    for (auto& g : pattern.groups) out.groups.push_back(g.name);

  std::vector<Configuration> before, base;
  for (size_t k = 0; k < request.phases.size(); ++k) {
    const PhaseWaypoints& phase = request.phases[k];
    const ConfigurationValidator& phaseValidator = validatorOf(facings[k]);
    const ConfigurationValidator& previousValidator = validatorOf(facings[k > 0 ? k - 1 : 0]);
    if (phase.waypoints.empty()) return Status::ioError("secondary: a primary phase has no waypoints");
    const bool last = k + 1 == request.phases.size();
    const std::vector<double> ts = phaseTimes(times, phase.t0, phase.t1, last);
    const std::vector<Configuration> raw = configurationsOf(phase.waypoints);
    const std::string& stance = actor.keyframes[k].stance.empty() ? actor.stance : actor.keyframes[k].stance;
    const Easing pace = phaseEasing(*easing, stance == "ground",
                                    std::hypot(raw.back()[0] - raw.front()[0], raw.back()[1] - raw.front()[1]));
    std::vector<Configuration> rawFrames = samplePhase(ArcLengthPath(raw, interpolator), phase.t0, phase.t1, ts, pace);
    before.insert(before.end(), rawFrames.begin(), rawFrames.end());

    // The frame at the next key frame's time (if on the grid) takes part in the corner fixes.
    std::vector<double> extended = ts;
    if (!last && std::find(times.begin(), times.end(), phase.t1) != times.end()) extended.push_back(phase.t1);

    // The most smoothing whose frames, and the motions between them, are all valid; failing
    // that, the same paths again with the frames retimed locally (more time where the path is
    // tight), the planner's own path last. For that second pass a planner path that the motion
    // check (finer than the planner's) finds touching between the planner's checked states is
    // first repaired there.
    const SmoothingLevel levels[] = {SmoothingLevel::kShortcutAndSpline, SmoothingLevel::kShortcut,
                                     SmoothingLevel::kNone};
    std::vector<Configuration> source = raw;
    std::vector<std::optional<std::vector<Configuration>>> paths(std::size(levels));
    auto pathOf = [&](size_t l) -> const std::vector<Configuration>& {
      if (!paths[l])
        paths[l] = smoothPath(source, phaseValidator, levels[l], deriveSeed(request.seed, static_cast<int>(k), 101),
                              kMotionResolution);
      return *paths[l];
    };
    std::optional<MotionFault> rawFault;
    bool accepted = false, repaired = false;
    std::optional<MotionFault> lastFault;
    for (int pass = 0; pass < 2 && !accepted; ++pass) {
      if (pass == 1) rawFault = firstMotionFault(phaseValidator, interpolator, raw);
      if (pass == 1 && rawFault) {
        auto fixed = repairPath(raw, phaseValidator, interpolator, deriveSeed(request.seed, static_cast<int>(k), 103),
                                kMotionResolution);
        if (!fixed) break;
        source = std::move(*fixed);
        paths.assign(std::size(levels), std::nullopt);
        repaired = true;
      }
      for (size_t l = 0; l < paths.size() && !accepted; ++l) {
        const bool retime = pass == 1;
        std::vector<Configuration> vertices = pathOf(l);
        if (retime) {
          auto dense = checkedPosesAlong(vertices, phaseValidator, interpolator, kMotionResolution);
          if (!dense) continue;  // a smoothing checked by OMPL at other poses than ours
          vertices = std::move(*dense);
        }
        ArcLengthPath timed(vertices, interpolator);
        std::vector<double> measures = phaseMeasures(timed, phase.t0, phase.t1, extended, pace);
        if (retime) {
          auto retimed = retimeFrames(timed, phaseValidator, interpolator, measures);
          if (!retimed) continue;
          measures = std::move(*retimed);
        } else {
          snapFramesToCorners(timed, phaseValidator, interpolator, measures);
        }
        std::vector<Configuration> frames;
        for (size_t i = 0; i < ts.size(); ++i) frames.push_back(timed.at(measures[i]));
        std::vector<Configuration> checked = frames;
        std::vector<const ConfigurationValidator*> checkers(frames.size(), &phaseValidator);
        if (!base.empty()) {  // the motion across the key frame, in the facing before it
          checked.insert(checked.begin(), base.back());
          checkers.insert(checkers.begin(), &previousValidator);
        }
        if (extended.size() > ts.size()) {
          checked.push_back(vertices.back());
          checkers.push_back(&phaseValidator);
        }
        auto fault = firstMotionFault(checkers, interpolator, checked);
        if (fault) {
          if (!retime) lastFault = fault;
          continue;
        }
        base.insert(base.end(), frames.begin(), frames.end());
        out.stats.smoothing.push_back(smoothingLevelName(levels[l]) + (repaired ? "+repaired" : "") +
                                      (retime ? "+retimed" : ""));
        accepted = true;
      }
    }
    if (!accepted) {
      size_t at = lastFault ? lastFault->frame - (base.empty() ? 0 : 1) : 0;
      const double t = ts.empty() ? phase.t0 : ts[std::min(at, ts.size() - 1)];
      return Status::failed(
          faultMessage(actor, k, t, lastFault ? lastFault->why : "", repaired ? std::nullopt : rawFault));
    }
  }
  if (base.size() != times.size()) return Status::internal("secondary: frames and frame times disagree");

  SwingRequest swing;
  swing.validator = &validator;
  swing.frameValidators = frameValidators;
  swing.interpolator = &interpolator;
  swing.pattern = SwingPattern::fromScene(pattern);
  swing.initial = swing.pattern.initialState();
  const std::vector<bool>& first = request.phases.front().waypoints.front().swingForward;
  if (first.size() == swing.pattern.groups().size()) {
    swing.initial = 0;
    for (size_t g = 0; g < first.size(); ++g)
      if (first[g]) swing.initial |= 1u << g;
  }
  swing.times = times;
  swing.base = base;
  for (auto& k : actor.keyframes) swing.keys.push_back({k.time, k.q});
  SwingResult swung = swingAlongPath(swing);

  if (auto fault = firstMotionFault(frameValidators, interpolator, swung.frames))
    return Status::internal("secondary: frame " + std::to_string(fault->frame) + " is invalid after the swing: " +
                            fault->why);
  for (auto& key : actor.keyframes)  // every entry a key frame specifies, exactly at its time
    for (size_t i = 0; i < times.size(); ++i)
      if (times[i] == key.time)
        for (size_t d = 0; d < static_cast<size_t>(kDof); ++d)
          if (key.q[d] && swung.frames[i][d] != *key.q[d])
            return Status::internal("secondary: the key frame at t = " + std::to_string(key.time) + " s is missed in " +
                                    configEntryName(static_cast<int>(d)));
  size_t followed = 0;
  for (size_t i = 0; i < times.size(); ++i) {
    TrajectoryFrame f;
    f.t = times[i];
    f.q = swung.frames[i];
    for (size_t g = 0; g < out.groups.size(); ++g)
      f.swing.push_back(g < swing.pattern.groups().size() && (swung.states[i] & (1u << g)) ? "forward" : "back");
    f.followed = swung.followed[i];
    f.facing = frameFacings[i];
    followed += f.followed ? 1 : 0;
    out.frames.push_back(std::move(f));
  }
  out.stats.pathLengthBefore = pelvisTrackLength(before);
  out.stats.pathLengthAfter = pelvisTrackLength(swung.frames);
  out.stats.pelvisJerkBefore = pelvisJerkRms(evenFrames(before, times, fps), fps);
  out.stats.pelvisJerkAfter = pelvisJerkRms(evenFrames(swung.frames, times, fps), fps);
  out.stats.swingFollowedShare = times.empty() ? 1.0 : static_cast<double>(followed) / static_cast<double>(times.size());
  return out;
}

}  // namespace sp
