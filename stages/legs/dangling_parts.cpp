#include "stages/legs/dangling_parts.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <nlohmann/json.hpp>

#include "motion/collision_world.h"
#include "pipeline/kinematics.h"

namespace sp {

namespace {

// The frames in the puppet's own frame, x' = sign * x + offset (sign = the facing), with the
// offset chosen at each turn so that x' runs on without a jump (as the legs stage does).
struct OwnFrames {
  std::vector<TimedConfiguration> frames;
  std::vector<int> sign;
  std::vector<double> offset;
};

OwnFrames toOwnFrames(const std::vector<TimedConfiguration>& frames, const std::vector<int>& facings) {
  OwnFrames own;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int sign = i < facings.size() && facings[i] < 0 ? -1 : 1;
    double offset = 0;
    if (i > 0) {
      offset = own.offset.back();
      if (sign != own.sign.back()) offset = own.sign.back() * frames[i].q[0] + offset - sign * frames[i].q[0];
    }
    own.frames.push_back(frames[i]);
    own.frames.back().q[0] = sign * frames[i].q[0] + offset;
    own.sign.push_back(sign);
    own.offset.push_back(offset);
  }
  return own;
}

// A copy of the puppet with no part that collides (the worlds below only answer for polygons).
Puppet withoutOutlines(Puppet puppet) {
  for (Joint& joint : puppet.joints) joint.part.outline.clear();
  puppet.props.clear();
  puppet.dangling.clear();
  return puppet;
}

// The obstacles seen in the own frame of a run of frames: x' = sign * x + offset.
NamedPolygons ownObstacles(const NamedPolygons& obstacles, int sign, double offset) {
  NamedPolygons mapped;
  for (const auto& [name, polygon] : obstacles) {
    Polygon p = polygon;
    for (Eigen::Vector2d& v : p) v.x() = sign * v.x() + offset;
    if (sign < 0) std::reverse(p.begin(), p.end());
    mapped.emplace_back(name, std::move(p));
  }
  return mapped;
}

class DanglingSimulation {
 public:
  DanglingSimulation(const Puppet& puppet, const NamedPolygons& obstacles, const OwnFrames& own,
                     const DanglingSettings& settings)
      : puppet_(puppet), kinematics_(puppet), own_(own), settings_(settings), sampler_(own.frames) {
    const Puppet bare = withoutOutlines(puppet);
    for (size_t i = 0; i < own.frames.size(); ++i) {
      if (i > 0 && own.sign[i] == own.sign[i - 1] && own.offset[i] == own.offset[i - 1]) {
        worldOfFrame_.push_back(worldOfFrame_.back());
        continue;
      }
      worlds_.push_back(std::make_unique<CollisionWorld>(ownObstacles(obstacles, own.sign[i], own.offset[i]), bare));
      worldOfFrame_.push_back(worlds_.size() - 1);
    }
    const double h = settings_.internalStep;
    steps_ = std::max(0L, static_cast<long>(std::ceil((sampler_.endTime() - sampler_.startTime()) / h - 1e-9)));
  }

  // The angles of dangling part d at every output frame.
  std::vector<double> run(size_t d) {
    const ExtraPart& part = puppet_.dangling[d];
    const double h = settings_.internalStep;
    // The pivot and the carrying joint's world angle at each internal step (k = -1 .. steps + 1).
    std::vector<Eigen::Vector2d> pivot;
    std::vector<double> carrier;
    for (long k = -1; k <= steps_ + 1; ++k) {
      const Configuration q = sampler_.at(timeOfStep(k));
      pivot.push_back(extraPartFrame(kinematics_.jointFrames(q), part, 0.0).translation());
      carrier.push_back(kinematics_.worldAngle(q, part.joint));
    }
    auto pivotAt = [&](long k) { return pivot[static_cast<size_t>(k + 1)]; };
    auto carrierAt = [&](long k) { return carrier[static_cast<size_t>(k + 1)]; };

    // It starts hanging straight down (within its limits), at rest.
    std::vector<PendulumState> history(static_cast<size_t>(steps_ + 1));
    history[0].angle = carrierAt(0) + std::clamp(-carrierAt(0), part.minAngle, part.maxAngle);
    history[0].velocity = 0;
    correctAtStep(part, history, 0, history[0].angle - carrierAt(0));
    for (long k = 0; k < steps_; ++k) {
      const PendulumState& now = history[static_cast<size_t>(k)];
      PendulumState next = legPendulumStep(now, pivotAt(k + 1) - pivotAt(k), (pivotAt(k + 1) - pivotAt(k - 1)) / (2 * h),
                                           h, part.pendulum, settings_.gravity);
      const double base = carrierAt(k + 1), baseVelocity = (carrierAt(k + 1) - carrierAt(k)) / h;
      softLimit(next, base, baseVelocity, part);
      const double rel = next.angle - base;
      if (rel < part.minAngle || rel > part.maxAngle) {  // the hard stop
        next.angle = base + std::clamp(rel, part.minAngle, part.maxAngle);
        next.velocity = baseVelocity;
      }
      history[static_cast<size_t>(k + 1)] = next;
      if ((k + 1) % settings_.contactEvery == 0) {
        const long previous = k + 1 - settings_.contactEvery;
        const double prefer = history[static_cast<size_t>(previous)].angle - carrierAt(previous);
        correctAtStep(part, history, k + 1, prefer);
      }
    }

    // The output frames: the swing interpolated between the internal steps, relative to the
    // frame's own carrier, checked again at the frame itself.
    std::vector<double> angles;
    for (size_t i = 0; i < own_.frames.size(); ++i) {
      const TimedConfiguration& f = own_.frames[i];
      const double u = (f.t - sampler_.startTime()) / h;
      const long k = std::clamp(static_cast<long>(std::floor(u + 1e-6)), 0L, steps_);
      const long k1 = std::min(k + 1, steps_);
      const double s = k == steps_ ? 0.0 : std::clamp(u - static_cast<double>(k), 0.0, 1.0);
      const double world = (1 - s) * history[static_cast<size_t>(k)].angle + s * history[static_cast<size_t>(k1)].angle;
      double rel = std::clamp(world - kinematics_.worldAngle(f.q, part.joint), part.minAngle, part.maxAngle);
      if (touches(part, f.q, rel, worldOfFrame_[i])) {
        const double prefer = angles.empty() ? rel : angles.back();
        auto found = search(part, f.q, rel, prefer, worldOfFrame_[i]);
        if (found) rel = *found;
        else ++stats_.framesWithContact;
      }
      angles.push_back(rel);
    }
    return angles;
  }

  const DanglingStats& stats() const { return stats_; }

 private:
  double timeOfStep(long k) const { return sampler_.startTime() + static_cast<double>(k) * settings_.internalStep; }

  // The world (own frame) whose obstacles hold at time t.
  size_t worldAt(double t) const {
    size_t i = 0;
    while (i + 1 < own_.frames.size() && own_.frames[i + 1].t <= t + 1e-9) ++i;
    return worldOfFrame_[i];
  }

  bool touches(const ExtraPart& part, const Configuration& q, double rel, size_t world) const {
    const Polygon outline = extraPartOutline(part, extraPartFrame(kinematics_.jointFrames(q), part, rel));
    return worlds_[world]->polygonContact(outline).has_value();
  }

  // The free angle nearest `start` (by grid steps, either way, inside the limits); of the two
  // sides at the first depth with a free angle, the one nearer `prefer`.
  std::optional<double> search(const ExtraPart& part, const Configuration& q, double start, double prefer,
                               size_t world) {
    ++stats_.searches;
    for (int depth = 1; depth <= settings_.maxDepth; ++depth) {
      std::optional<double> best;
      bool inside = false;
      for (int side : {-1, 1}) {
        const double rel = start + side * depth * settings_.gridStep;
        if (rel < part.minAngle || rel > part.maxAngle) continue;
        inside = true;
        ++stats_.collisionChecks;
        if (touches(part, q, rel, world)) continue;
        if (!best || std::abs(rel - prefer) < std::abs(*best - prefer)) best = rel;
      }
      if (best) {
        ++stats_.searchesFound;
        return best;
      }
      if (!inside) break;
    }
    return std::nullopt;
  }

  // At internal step k: a part that touches an obstacle is put at the nearest free angle, where
  // it then moves with its carrier (it lies against the obstacle, its swing spent).
  void correctAtStep(const ExtraPart& part, std::vector<PendulumState>& history, long k, double prefer) {
    const Configuration q = sampler_.at(timeOfStep(k));
    const double base = kinematics_.worldAngle(q, part.joint);
    PendulumState& state = history[static_cast<size_t>(k)];
    const size_t world = worldAt(timeOfStep(k));
    if (!touches(part, q, state.angle - base, world)) return;
    auto found = search(part, q, state.angle - base, prefer, world);
    if (!found) return;
    const Configuration before = sampler_.at(timeOfStep(k - 1));
    state.angle = base + *found;
    state.velocity = (base - kinematics_.worldAngle(before, part.joint)) / settings_.internalStep;
  }

  // A soft limit: over the last `softZone` of the range (never more than half way to the rest
  // angle) a critically damped spring pushes the part back, so a swing is turned, not stopped.
  void softLimit(PendulumState& s, double base, double baseVelocity, const ExtraPart& part) const {
    applySoftLimit(s, base, baseVelocity, part.minAngle, part.maxAngle, part.angle, settings_.softZone,
                   settings_.softStiffness, settings_.internalStep);
  }

  const Puppet& puppet_;
  Kinematics kinematics_;
  const OwnFrames& own_;
  DanglingSettings settings_;
  TimedPathSampler sampler_;
  std::vector<std::unique_ptr<CollisionWorld>> worlds_;
  std::vector<size_t> worldOfFrame_;
  long steps_ = 0;
  DanglingStats stats_;
};

}  // namespace

StatusOr<DanglingMotion> computeDanglingMotion(const Puppet& puppet, const NamedPolygons& obstacles,
                                               const std::vector<TimedConfiguration>& frames,
                                               const std::vector<int>& facings, const DanglingSettings& settings) {
  DanglingMotion motion;
  motion.angles.assign(frames.size(), {});
  if (puppet.dangling.empty() || frames.empty()) return motion;
  if (!facings.empty() && facings.size() != frames.size())
    return Status::internal("dangling parts: a facing per frame is needed");
  for (size_t i = 1; i < frames.size(); ++i)
    if (!(frames[i].t > frames[i - 1].t)) return Status::internal("dangling parts: frame times must increase");
  if (settings.internalStep <= 0 || settings.contactEvery < 1)
    return Status::internal("dangling parts: the internal step must be positive");
  const OwnFrames own = toOwnFrames(frames, facings);
  DanglingSimulation simulation(puppet, obstacles, own, settings);
  for (size_t d = 0; d < puppet.dangling.size(); ++d) {
    const std::vector<double> angles = simulation.run(d);
    for (size_t i = 0; i < frames.size(); ++i) motion.angles[i].push_back(angles[i]);
  }
  motion.stats = simulation.stats();
  return motion;
}

Polygon danglingOutline(const Puppet& puppet, size_t index, const Configuration& q, int facing, double angle) {
  const ExtraPart& part = puppet.dangling.at(index);
  return extraPartOutline(part, extraPartFrame(Kinematics(puppet).jointFrames(q, facing), part, angle));
}

std::vector<std::map<std::string, double>> danglingByName(const Puppet& puppet, const DanglingMotion& motion) {
  std::vector<std::map<std::string, double>> out;
  for (const std::vector<double>& frame : motion.angles) {
    std::map<std::string, double> named;
    for (size_t d = 0; d < frame.size() && d < puppet.dangling.size(); ++d) named[puppet.dangling[d].part.name] = frame[d];
    out.push_back(std::move(named));
  }
  return out;
}

nlohmann::json danglingStatsJson(const DanglingStats& stats) {
  return {{"searches", stats.searches},
          {"searches_found", stats.searchesFound},
          {"collision_checks", stats.collisionChecks},
          {"frames_with_contact", stats.framesWithContact}};
}

}  // namespace sp
