#include "stages/legs/avoidance.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "stages/legs/retiming.h"

namespace sp {

Configuration configurationAtPosition(const std::vector<TimedConfiguration>& frames, const std::vector<int>& facings,
                                      double position, int* facing) {
  const long last = static_cast<long>(frames.size()) - 1;
  const double p = std::clamp(position, 0.0, static_cast<double>(last));
  const long i = std::min(static_cast<long>(std::floor(p)), last);
  const long j = std::min(i + 1, last);
  const double s = p - static_cast<double>(i);
  if (facing) {
    const long nearer = s < 0.5 ? i : j;
    *facing = static_cast<size_t>(nearer) < facings.size() && facings[static_cast<size_t>(nearer)] < 0 ? -1 : 1;
  }
  if (s <= 0 || i == j) return frames[static_cast<size_t>(i)].q;
  Configuration q;
  for (int d = 0; d < kDof; ++d)
    q[d] = frames[static_cast<size_t>(i)].q[d] + s * (frames[static_cast<size_t>(j)].q[d] - frames[static_cast<size_t>(i)].q[d]);
  return q;
}

StatusOr<AvoidanceResult> legMotionAvoiding(const AvoidanceRequest& request) {
  const std::vector<TimedConfiguration>& frames = request.frames;
  const long n = static_cast<long>(frames.size());
  std::vector<double> times;
  for (const TimedConfiguration& f : frames) times.push_back(f.t);
  MovingObstacles others(*request.puppet, request.avoided, times);

  // The frames at (or either side of) each key frame keep their timing.
  std::vector<long> anchors;
  for (const KeyFrame& key : request.keys) {
    auto it = std::lower_bound(times.begin(), times.end(), key.time - 1e-9);
    const long j = static_cast<long>(it - times.begin());
    if (j < n) anchors.push_back(j);
    if (j < n && std::abs(times[static_cast<size_t>(j)] - key.time) > 1e-9 && j > 0) anchors.push_back(j - 1);
  }

  // (frame, position in substeps) the rebuilt legs showed to touch: forbidden in later rounds.
  RetimingRequest retiming;
  retiming.frames = n;
  retiming.anchors = anchors;
  std::set<std::pair<long, long>> forbidden;
  retiming.clear = [&](long frame, double position) {
    if (forbidden.count({frame, std::lround(position * retiming.substeps)})) return false;
    int facing = 1;
    const Configuration q = configurationAtPosition(frames, request.facings, position, &facing);
    return others.clearance(frame, q, facing) >= request.margin;
  };

  AvoidanceResult result;
  for (int round = 0; round < request.rounds; ++round) {
    result.rounds = round + 1;
    const Retiming timing = retimeAlongPath(retiming);
    if (timing.outcome == RetimingOutcome::kBlocked) {
      result.outcome = AvoidanceOutcome::kBlocked;
      const long at = std::clamp<long>(timing.blockedFrame, 0, n - 1);
      result.blockedTime = times[static_cast<size_t>(at)];
      result.meetTime = result.blockedTime;
      for (long i = 0; i < n; ++i)
        if (!retiming.clear(i, static_cast<double>(i))) {
          result.meetTime = times[static_cast<size_t>(i)];
          break;
        }
      int facing = 1;
      const Configuration q = configurationAtPosition(frames, request.facings, static_cast<double>(at), &facing);
      auto who = others.touching(at, q, facing);
      result.blockedBy = who ? *who : request.avoided.front().name;
      if (!who)  // not touching on its own timing there: the nearest avoided actor is in the way
        for (const AvoidedActor& a : request.avoided) {
          MovingObstacles one(*request.puppet, {a}, {times[static_cast<size_t>(at)]});
          if (one.clearance(0, q, facing) < request.margin) {
            result.blockedBy = a.name;
            break;
          }
        }
      return result;
    }
    std::vector<TimedConfiguration> retimed(frames.size());
    result.facings.assign(frames.size(), 1);
    result.framesRetimed = timing.framesChanged;
    for (long i = 0; i < n; ++i) {
      retimed[static_cast<size_t>(i)].t = times[static_cast<size_t>(i)];
      retimed[static_cast<size_t>(i)].q = configurationAtPosition(frames, request.facings, timing.position[static_cast<size_t>(i)],
                                                                  &result.facings[static_cast<size_t>(i)]);
    }
    auto motion = computeLegMotion(*request.puppet, *request.obstacles, retimed, request.settings, request.keys,
                                   result.facings);
    if (!motion.isOk()) return motion.status();
    result.motion = std::move(*motion);
    bool touched = false;
    for (long i = 0; i < n; ++i) {
      const Configuration& q = result.motion.frames[static_cast<size_t>(i)].q;
      if (!others.touching(i, q, result.facings[static_cast<size_t>(i)])) continue;
      touched = true;
      const long p = std::lround(timing.position[static_cast<size_t>(i)] * retiming.substeps);
      for (long d = -retiming.substeps; d <= retiming.substeps; ++d) forbidden.insert({i, p + d});
    }
    if (!touched) return result;
  }
  // Legs kept touching after every round: say where they touch first.
  for (long i = 0; i < n; ++i) {
    auto who = others.touching(i, result.motion.frames[static_cast<size_t>(i)].q, result.facings[static_cast<size_t>(i)]);
    if (!who) continue;
    result.outcome = AvoidanceOutcome::kBlocked;
    result.blockedTime = result.meetTime = times[static_cast<size_t>(i)];
    result.blockedBy = *who;
    break;
  }
  return result;
}

}  // namespace sp
