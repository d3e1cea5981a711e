#include "stages/secondary/swing_along_path.h"

#include <algorithm>
#include <cmath>

#include "stages/secondary/path_timing.h"
#include "stages/secondary/motion_check.h"

namespace sp {

namespace {

// The state machine run along the base frames: the arms' preferred (swung) values per frame.
std::vector<Configuration> runStateMachine(const SwingRequest& r, std::vector<SwingState>& states) {
  std::vector<Configuration> swung(r.base.size());
  states.assign(r.base.size(), r.initial);
  if (r.base.empty()) return swung;
  SwingState state = r.initial;
  swung[0] = r.base[0];
  SwingState still = state;  // the swing's own pose at the start: the followers in proportion
  r.pattern.follow(r.base[0].data(), swung[0].data(), still);
  for (size_t i = 1; i < r.base.size(); ++i) {
    Configuration to = r.base[i];
    r.pattern.follow(swung[i - 1].data(), to.data(), state);
    swung[i] = to;
    states[i] = state;
  }
  return swung;
}

// Value of pattern dim d of `swung` at time t (linear between the frames around t).
double swungAt(const SwingRequest& r, const std::vector<Configuration>& swung, double t, int d) {
  auto k = static_cast<size_t>(d);
  auto it = std::lower_bound(r.times.begin(), r.times.end(), t);
  if (it == r.times.end()) return swung.back()[k];
  size_t i = static_cast<size_t>(it - r.times.begin());
  if (*it == t || i == 0) return swung[i][k];
  double f = (t - r.times[i - 1]) / (r.times[i] - r.times[i - 1]);
  return swung[i - 1][k] + f * (swung[i][k] - swung[i - 1][k]);
}

// The swung values moved so that every key frame's pattern entries are met at its time (and the
// first frame is the start pose): the difference at each key frame is spread over the
// neighbouring phases with an eased weight.
void pinToKeyFrames(const SwingRequest& r, std::vector<Configuration>& swung) {
  if (r.keys.empty() || swung.empty()) return;
  const Puppet& puppet = r.validator->world().kinematics().puppet();
  for (auto& group : r.pattern.groups())
    for (int d : group.dims) {
      auto k = static_cast<size_t>(d);
      std::vector<double> offset;
      for (auto& key : r.keys) offset.push_back(key.q[k] ? *key.q[k] - swungAt(r, swung, key.time, d) : 0.0);
      offset[0] = 0;
      // The first frame is the planner's start pose, all of it; the swing takes over from it
      // within r.startBlendSeconds.
      const double start = r.base[0][k] - swung[0][k];
      const Joint* joint = nullptr;
      for (auto& j : puppet.joints)
        if (configIndexOfJoint(j.id) == d) joint = &j;
      for (size_t i = 0; i < swung.size(); ++i) {
        const double t = r.times[i];
        size_t p = 0;
        while (p + 2 < r.keys.size() && t >= r.keys[p + 1].time) ++p;
        double span = r.keys.size() > 1 ? r.keys[p + 1].time - r.keys[p].time : 0;
        double u = span > 0 ? (t - r.keys[p].time) / span : 0;
        double w = easedProgress(u, Easing::kEase);
        double add = r.keys.size() > 1 ? (1 - w) * offset[p] + w * offset[p + 1] : offset[0];
        const double since = t - r.times.front();
        if (since < r.startBlendSeconds)
          add += start * (1 - easedProgress(since / r.startBlendSeconds, Easing::kEase));
        if (add == 0) continue;
        double v = swung[i][k] + add;
        if (joint) v = std::clamp(v, joint->minAngle, joint->maxAngle);
        swung[i][k] = v;
      }
      swung[0][k] = r.base[0][k];
      for (size_t n = 0; n < r.keys.size(); ++n)  // exact at the key frames
        if (r.keys[n].q[k])
          for (size_t i = 0; i < swung.size(); ++i)
            if (r.times[i] == r.keys[n].time) swung[i][k] = *r.keys[n].q[k];
    }
}

// Base frame i with group g's dims a share w of the way to the swung values.
Configuration blended(const SwingRequest& r, const std::vector<Configuration>& swung, size_t i, size_t g, double w) {
  Configuration q = r.base[i];
  for (int d : r.pattern.groups()[g].dims) {
    auto k = static_cast<size_t>(d);
    q[k] = w >= 1 ? swung[i][k] : r.base[i][k] + w * (swung[i][k] - r.base[i][k]);
  }
  return q;
}

// Base frame i with every group its share of the way to the swung values.
Configuration composed(const SwingRequest& r, const std::vector<Configuration>& swung,
                       const std::vector<std::vector<double>>& share, size_t i) {
  Configuration q = r.base[i];
  for (size_t g = 0; g < share[i].size(); ++g) {
    Configuration one = blended(r, swung, i, g, share[i][g]);
    for (int d : r.pattern.groups()[g].dims) q[static_cast<size_t>(d)] = one[static_cast<size_t>(d)];
  }
  return q;
}

// The validator of frame i's facing.
const ConfigurationValidator& validatorAt(const SwingRequest& r, size_t i) {
  return r.frameValidators.empty() ? *r.validator : *r.frameValidators[i];
}

// Frame i's pose is valid in its facing, and at a turn in the facing before as well.
bool poseValidAt(const SwingRequest& r, size_t i, const Configuration& q) {
  if (!validatorAt(r, i).valid(q)) return false;
  return i == 0 || &validatorAt(r, i - 1) == &validatorAt(r, i) || validatorAt(r, i - 1).valid(q);
}

// The largest share w such that every blend from the base (w = 0) up to w is free, sampled in
// sixteenths and refined by bisection; 1 when the swung pose itself is free.
double largestFreeShare(const SwingRequest& r, const std::vector<Configuration>& swung, size_t i, size_t g) {
  auto valid = [&](const Configuration& q) { return poseValidAt(r, i, q); };
  if (valid(blended(r, swung, i, g, 1.0))) return 1.0;
  double lo = 0, hi = 1;
  for (int n = 1; n <= 16; ++n) {
    double w = n / 16.0;
    if (!valid(blended(r, swung, i, g, w))) {
      hi = w;
      break;
    }
    lo = w;
  }
  for (int n = 0; n < 6; ++n) {
    double mid = 0.5 * (lo + hi);
    (valid(blended(r, swung, i, g, mid)) ? lo : hi) = mid;
  }
  return lo;
}

// Limits how fast a share can change from frame to frame (only ever lowering shares).
void limitRate(std::vector<std::vector<double>>& share, double step) {
  for (size_t i = 1; i < share.size(); ++i)
    for (size_t g = 0; g < share[i].size(); ++g) share[i][g] = std::min(share[i][g], share[i - 1][g] + step);
  for (size_t i = share.size(); i-- > 1;)
    for (size_t g = 0; g < share[i].size(); ++g) share[i - 1][g] = std::min(share[i - 1][g], share[i][g] + step);
}

// Lowers shares until the motion of every group between consecutive frames is valid; returns
// whether anything changed.
bool repairMotions(const SwingRequest& r, const std::vector<Configuration>& swung,
                   std::vector<std::vector<double>>& share) {
  bool changed = false;
  for (size_t i = 1; i < share.size(); ++i)
    for (size_t g = 0; g < share[i].size(); ++g) {
      double& a = share[i - 1][g];
      double& b = share[i][g];
      if (a == 0 && b == 0) continue;  // the base motion, valid by construction
      if (motionInteriorValid(validatorAt(r, i - 1), *r.interpolator, blended(r, swung, i - 1, g, a),
                              blended(r, swung, i, g, b)))
        continue;
      a = a < 0.02 ? 0 : 0.5 * a;
      b = b < 0.02 ? 0 : 0.5 * b;
      changed = true;
    }
  return changed;
}

}  // namespace

SwingResult swingAlongPath(const SwingRequest& r) {
  SwingResult result;
  const size_t n = r.base.size();
  const size_t groups = r.pattern.empty() ? 0 : r.pattern.groups().size();
  std::vector<Configuration> swung = groups ? runStateMachine(r, result.states) : r.base;
  if (!groups) result.states.assign(n, 0);
  if (groups) pinToKeyFrames(r, swung);

  result.share.assign(n, std::vector<double>(groups, 1.0));
  for (size_t i = 0; i < n; ++i)
    for (size_t g = 0; g < groups; ++g) result.share[i][g] = largestFreeShare(r, swung, i, g);
  double fps = n > 1 && r.times[1] > r.times[0] ? 1.0 / (r.times[1] - r.times[0]) : 25.0;
  const double step = 1.0 / std::max(1.0, r.rampSeconds * fps);
  limitRate(result.share, step);
  for (int round = 0; round < 64 && repairMotions(r, swung, result.share); ++round) limitRate(result.share, step);
  // Whatever still fails after the rounds goes back to the base pose, whose motion is valid.
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 1; i < n; ++i)
      for (size_t g = 0; g < groups; ++g) {
        double& a = result.share[i - 1][g];
        double& b = result.share[i][g];
        if ((a != 0 || b != 0) &&
            !motionInteriorValid(validatorAt(r, i - 1), *r.interpolator, blended(r, swung, i - 1, g, a),
                                 blended(r, swung, i, g, b))) {
          a = b = 0;
          changed = true;
        }
      }
  }

  // The groups' motions were checked one at a time, but the whole pose's motion is sampled at
  // other poses (its step count counts every moving joint): where that fails, every group at
  // both frames goes back to the base, whose motion is the one the phase was accepted with.
  for (bool changed = groups > 0; changed;) {
    changed = false;
    for (size_t i = 1; i < n; ++i) {
      bool swinging = false;
      for (size_t g = 0; g < groups; ++g) swinging = swinging || result.share[i - 1][g] != 0 || result.share[i][g] != 0;
      if (!swinging || motionInteriorValid(validatorAt(r, i - 1), *r.interpolator, composed(r, swung, result.share, i - 1),
                                           composed(r, swung, result.share, i)))
        continue;
      for (size_t g = 0; g < groups; ++g) result.share[i - 1][g] = result.share[i][g] = 0;
      changed = true;
    }
  }

  result.frames.resize(n);
  result.followed.assign(n, true);
  for (size_t i = 0; i < n; ++i) {
    result.frames[i] = composed(r, swung, result.share, i);
    for (size_t g = 0; g < groups; ++g)
      if (result.share[i][g] < 1) result.followed[i] = false;
  }
  return result;
}

}  // namespace sp
