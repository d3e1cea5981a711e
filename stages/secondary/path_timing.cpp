#include "stages/secondary/path_timing.h"

#include <algorithm>
#include <cmath>

namespace sp {

StatusOr<Easing> easingFromName(const std::string& name) {
  if (name == "walk") return Easing::kWalk;
  if (name == "ease") return Easing::kEase;
  if (name == "linear") return Easing::kLinear;
  return Status::badInput("timing.easing must be walk, ease or linear, not '" + name + "'");
}

double easedProgress(double u, Easing easing) { return phaseProgress(u, easing, 1.0); }

double walkRampShare(double duration) {
  if (!(duration > 0)) return kWalkRampMaxShare;
  return std::min(kWalkRampSeconds / duration, kWalkRampMaxShare);
}

double walkingPaceProgress(double u, double rampShare) {
  u = std::clamp(u, 0.0, 1.0);
  const double r = std::clamp(rampShare, 1e-9, 0.5);
  const double pace = 1 / (1 - r);  // the steady speed, in path shares per phase
  // Distance covered x of the way through a ramp, in units of pace * r: the integral of the
  // smootherstep 10x^3 - 15x^4 + 6x^5, which is 1/2 at x = 1.
  auto rampDistance = [](double x) { return x * x * x * x * (2.5 + x * (x - 3)); };
  if (u >= 1) return 1;
  if (u <= r) return pace * r * rampDistance(u / r);
  if (u >= 1 - r) return 1 - pace * r * rampDistance((1 - u) / r);
  return pace * (u - r / 2);
}

double phaseProgress(double u, Easing easing, double duration) {
  u = std::clamp(u, 0.0, 1.0);
  switch (easing) {
    case Easing::kLinear: return u;
    case Easing::kWalk: return walkingPaceProgress(u, walkRampShare(duration));
    case Easing::kEase: break;
  }
  return u * u * u * (u * (6 * u - 15) + 10);
}

Easing phaseEasing(Easing scene, bool grounded, double pelvisTravel) {
  if (scene != Easing::kWalk) return scene;
  return grounded && pelvisTravel >= kWalkMinTravel ? Easing::kWalk : Easing::kEase;
}

ArcLengthPath::ArcLengthPath(std::vector<Configuration> vertices, const PoseInterpolator& interpolator)
    : vertices_(std::move(vertices)), interpolator_(interpolator) {
  cumulative_.push_back(0);
  for (size_t i = 1; i < vertices_.size(); ++i) {
    const Configuration& a = vertices_[i - 1];
    const Configuration& b = vertices_[i];
    double turn = 0;
    for (int k = 2; k < kDof; ++k) {
      double d = interpolator_.delta(a, b, k);
      turn += d * d;
    }
    double step = std::hypot(b[0] - a[0], b[1] - a[1]) + kTurnMetresPerRadian * std::sqrt(turn);
    cumulative_.push_back(cumulative_.back() + step);
  }
}

Configuration ArcLengthPath::at(double s) const {
  if (vertices_.size() == 1 || s <= 0) return vertices_.front();
  if (s >= length()) return vertices_.back();
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  size_t i = static_cast<size_t>(it - cumulative_.begin());  // cumulative_[i - 1] <= s < cumulative_[i]
  double span = cumulative_[i] - cumulative_[i - 1];
  double f = span > 0 ? (s - cumulative_[i - 1]) / span : 1.0;
  return interpolator_.interpolate(vertices_[i - 1], vertices_[i], f);
}

std::vector<double> phaseMeasures(const ArcLengthPath& path, double t0, double t1, const std::vector<double>& times,
                                  Easing easing) {
  std::vector<double> measures;
  measures.reserve(times.size());
  for (double t : times) {
    if (t <= t0) measures.push_back(0);
    else if (t >= t1) measures.push_back(path.length());
    else measures.push_back(phaseProgress((t - t0) / (t1 - t0), easing, t1 - t0) * path.length());
  }
  return measures;
}

std::vector<Configuration> samplePhase(const ArcLengthPath& path, double t0, double t1,
                                       const std::vector<double>& times, Easing easing) {
  std::vector<Configuration> poses;
  for (double s : phaseMeasures(path, t0, t1, times, easing)) poses.push_back(path.at(s));
  return poses;
}

std::vector<double> frameTimes(const std::vector<double>& keyTimes, double fps) {
  std::vector<double> times;
  if (keyTimes.empty() || fps <= 0) return times;
  const double first = keyTimes.front(), last = keyTimes.back();
  const double snap = 1e-9;
  for (long i = 0;; ++i) {
    double t = first + static_cast<double>(i) / fps;
    if (t > last + snap) break;
    for (double k : keyTimes)
      if (std::abs(t - k) <= snap) t = k;
    times.push_back(t);
  }
  if (times.back() != last) times.push_back(last);
  return times;
}

}  // namespace sp
