#include "stages/legs/leg_motion.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "pipeline/kinematics.h"

namespace sp {

namespace {

// Both segments of one leg, in world angles.
struct LegState {
  PendulumState thigh, shin;
};

// Relative joint angles (thigh to pelvis, shin to thigh) of a leg state under pelvis angle theta.
std::pair<double, double> relativeAngles(const LegState& s, double theta) {
  return {s.thigh.angle - theta, s.shin.angle - s.thigh.angle};
}

// Writes the leg's relative angles into q.
void writeLeg(Configuration& q, const Leg& leg, double thigh, double shin) {
  q[configIndexOfJoint(leg.thigh)] = thigh;
  q[configIndexOfJoint(leg.shin)] = shin;
}

// The leg placed at relative angles (thigh, shin) and moving rigidly with the pelvis (the
// correction is an inelastic contact: the swing into the obstacle stops).
LegState legAt(double theta, double thetaVelocity, double thigh, double shin) {
  LegState s;
  s.thigh = {theta + thigh, thetaVelocity};
  s.shin = {theta + thigh + shin, thetaVelocity};
  return s;
}

// Output-frame bookkeeping of the searches.
struct SearchTally {
  long searches = 0, found = 0, checks = 0, depthSum = 0;
  int maxDepth = 0;
  void add(const LegSearchResult& r) {
    ++searches;
    checks += r.checks;
    if (!r.found) return;
    ++found;
    depthSum += r.depth;
    maxDepth = std::max(maxDepth, r.depth);
  }
};

// The fixed-step simulation of all legs along the sampled trajectory.
class LegSimulation {
 public:
  LegSimulation(const Puppet& puppet, const std::vector<Leg>& legs, const NamedPolygons& obstacles,
                const std::vector<TimedConfiguration>& trajectory, const LegMotionSettings& settings)
      : puppet_(puppet), kinematics_(puppet), legs_(legs), sampler_(trajectory), settings_(settings) {
    for (const Leg& leg : legs_) checkers_.push_back(std::make_unique<LegCollisionChecker>(obstacles, puppet, leg));
    const double h = settings_.internalStep;
    steps_ = static_cast<long>(std::ceil((sampler_.endTime() - sampler_.startTime()) / h - 1e-9));
    steps_ = std::max(steps_, 0L);
    base_.reserve(static_cast<size_t>(steps_ + 3));
    for (long k = -1; k <= steps_ + 1; ++k) base_.push_back(sampler_.at(timeOfStep(k)));
    history_.assign(legs_.size(), std::vector<LegState>(static_cast<size_t>(steps_ + 1)));
    correctedAt_.assign(static_cast<size_t>(steps_ + 1), 0);
    unresolvedAt_.assign(static_cast<size_t>(steps_ + 1), 0);
  }

  // Runs every internal step.
  void run() {
    for (size_t l = 0; l < legs_.size(); ++l) {
      const Leg& leg = legs_[l];
      const double theta = baseAt(0)[2];
      const double thigh = clampToLimits(puppet_.joint(leg.thigh), -theta);  // hanging straight down
      const double shin = clampToLimits(puppet_.joint(leg.shin), -(theta + thigh));
      history_[l][0] = legAt(theta, 0, thigh, shin);
      previousTick_.push_back({thigh, shin});
    }
    correctAtTick(0);
    for (long k = 0; k < steps_; ++k) {
      for (size_t l = 0; l < legs_.size(); ++l) history_[l][static_cast<size_t>(k + 1)] = stepLeg(l, k);
      if ((k + 1) % settings_.contactEvery == 0) correctAtTick(k + 1);
    }
  }

  // The legs at an output time, before any output correction: world angles interpolated
  // between the internal steps around t, as relative angles under the frame's pelvis angle.
  Configuration legsAtTime(double t, Configuration q) const {
    const double u = (t - sampler_.startTime()) / settings_.internalStep;
    long k = std::clamp(static_cast<long>(std::floor(u + 1e-6)), 0L, steps_);
    const double f = k == steps_ ? 0.0 : std::clamp(u - static_cast<double>(k), 0.0, 1.0);
    const long k1 = std::min(k + 1, steps_);
    for (size_t l = 0; l < legs_.size(); ++l) {
      const LegState& a = history_[l][static_cast<size_t>(k)];
      const LegState& b = history_[l][static_cast<size_t>(k1)];
      const double thighWorld = f < 1e-6 ? a.thigh.angle : (1 - f) * a.thigh.angle + f * b.thigh.angle;
      const double shinWorld = f < 1e-6 ? a.shin.angle : (1 - f) * a.shin.angle + f * b.shin.angle;
      const double thigh = clampToLimits(puppet_.joint(legs_[l].thigh), thighWorld - q[2]);
      const double shin = clampToLimits(puppet_.joint(legs_[l].shin), shinWorld - thighWorld);
      writeLeg(q, legs_[l], thigh, shin);
    }
    return q;
  }

  // The last internal step at or before time t.
  long stepAtTime(double t) const {
    const double u = (t - sampler_.startTime()) / settings_.internalStep;
    return std::clamp(static_cast<long>(std::floor(u + 1e-6)), -1L, steps_);
  }
  bool correctedAt(long k) const { return correctedAt_[static_cast<size_t>(k)] != 0; }
  bool unresolvedAt(long k) const { return unresolvedAt_[static_cast<size_t>(k)] != 0; }
  const LegCollisionChecker& checker(size_t l) const { return *checkers_[l]; }
  SearchTally& tally() { return tally_; }

 private:
  double timeOfStep(long k) const { return sampler_.startTime() + static_cast<double>(k) * settings_.internalStep; }
  const Configuration& baseAt(long k) const { return base_[static_cast<size_t>(k + 1)]; }

  // One internal step of one leg from step k to k + 1: the thigh swings from the hip, then the
  // shin from the knee, which the thigh's new angle has moved.
  LegState stepLeg(size_t l, long k) const {
    const Leg& leg = legs_[l];
    const double h = settings_.internalStep;
    const Configuration &qm = baseAt(k - 1), &q0 = baseAt(k), &qp = baseAt(k + 1);
    const LegState& now = history_[l][static_cast<size_t>(k)];
    LegState next = now;

    const Eigen::Vector2d hipM = kinematics_.pivotWorld(qm, leg.thigh), hip0 = kinematics_.pivotWorld(q0, leg.thigh),
                          hipP = kinematics_.pivotWorld(qp, leg.thigh);
    next.thigh = legPendulumStep(now.thigh, hipP - hip0, (hipP - hipM) / (2 * h), h,
                                 *puppet_.joint(leg.thigh).pendulum, settings_.gravity);
    const Joint& thighJoint = puppet_.joint(leg.thigh);
    const double thighRelative = next.thigh.angle - qp[2];
    if (thighRelative < thighJoint.minAngle || thighRelative > thighJoint.maxAngle) {
      next.thigh.angle = qp[2] + clampToLimits(thighJoint, thighRelative);  // stopped by the hip's limit
      next.thigh.velocity = (qp[2] - q0[2]) / h;
    }

    // The knee a step back is placed with the thigh's current velocity, so a correction or a
    // limit stop does not read as a jerk of the knee.
    auto kneeAt = [&](Configuration q, double thighWorld) {
      q[configIndexOfJoint(leg.thigh)] = thighWorld - q[2];
      return kinematics_.pivotWorld(q, leg.shin);
    };
    const Eigen::Vector2d kneeM = kneeAt(qm, now.thigh.angle - h * now.thigh.velocity);
    const Eigen::Vector2d knee0 = kneeAt(q0, now.thigh.angle), kneeP = kneeAt(qp, next.thigh.angle);
    next.shin = legPendulumStep(now.shin, kneeP - knee0, (kneeP - kneeM) / (2 * h), h,
                                *puppet_.joint(leg.shin).pendulum, settings_.gravity);
    const Joint& shinJoint = puppet_.joint(leg.shin);
    const double shinRelative = next.shin.angle - next.thigh.angle;
    if (shinRelative < shinJoint.minAngle || shinRelative > shinJoint.maxAngle) {
      next.shin.angle = next.thigh.angle + clampToLimits(shinJoint, shinRelative);  // the knee's stop
      next.shin.velocity = next.thigh.velocity;
    }
    return next;
  }

  // Collision correction of every leg at internal step k; the corrected pose feeds the pendulum.
  void correctAtTick(long k) {
    const Configuration& q0 = baseAt(k);
    const double thetaVelocity = (q0[2] - baseAt(k - 1)[2]) / settings_.internalStep;
    for (size_t l = 0; l < legs_.size(); ++l) {
      LegState& state = history_[l][static_cast<size_t>(k)];
      auto [thigh, shin] = relativeAngles(state, q0[2]);
      Configuration q = q0;
      writeLeg(q, legs_[l], thigh, shin);
      if (!checkers_[l]->isFree(q)) {
        LegSearchResult r =
            searchFreeLegPose(*checkers_[l], q, previousTick_[l].first, previousTick_[l].second, settings_.search);
        tally_.add(r);
        correctedAt_[static_cast<size_t>(k)] = 1;
        if (r.found) {
          thigh = r.thigh, shin = r.shin;
        } else {  // keep the planner's (collision-free) leg pose here
          unresolvedAt_[static_cast<size_t>(k)] = 1;
          thigh = q0[configIndexOfJoint(legs_[l].thigh)], shin = q0[configIndexOfJoint(legs_[l].shin)];
        }
        state = legAt(q0[2], thetaVelocity, thigh, shin);
      }
      previousTick_[l] = {thigh, shin};
    }
  }

  const Puppet& puppet_;
  Kinematics kinematics_;
  std::vector<Leg> legs_;
  TimedPathSampler sampler_;
  LegMotionSettings settings_;
  std::vector<std::unique_ptr<LegCollisionChecker>> checkers_;
  long steps_ = 0;
  std::vector<Configuration> base_;               // sampled trajectory at steps -1 .. steps + 1
  std::vector<std::vector<LegState>> history_;    // per leg, per step
  std::vector<char> correctedAt_, unresolvedAt_;  // per step
  std::vector<std::pair<double, double>> previousTick_;
  SearchTally tally_;
};

Status checkInputs(const Puppet& puppet, const std::vector<Leg>& legs,
                   const std::vector<TimedConfiguration>& trajectory, const LegMotionSettings& settings) {
  if (trajectory.empty()) return Status::badInput("legs: the trajectory has no frames");
  for (size_t i = 0; i < trajectory.size(); ++i) {
    for (double v : trajectory[i].q)
      if (!std::isfinite(v)) return Status::badInput("legs: frame " + std::to_string(i) + " has a non-finite value");
    if (i > 0 && !(trajectory[i].t > trajectory[i - 1].t))
      return Status::badInput("legs: frame times must increase (frame " + std::to_string(i) + ")");
  }
  if (!(settings.internalStep > 0) || settings.contactEvery < 1 || !(settings.search.gridStep > 0) ||
      settings.search.maxDepth < 0)
    return Status::internal("legs: bad settings");
  if (legs.empty()) return Status::badInput("legs: puppet '" + puppet.name + "' has no pendulum legs");
  for (const Leg& leg : legs)
    for (int id : {leg.thigh, leg.shin})
      if (!(puppet.joint(id).pendulum->length > 0))
        return Status::badInput("legs: joint " + std::to_string(id) + " has a non-positive pendulum length");
  return Status::ok();
}

}  // namespace

StatusOr<LegMotion> computeLegMotion(const Puppet& puppet, const NamedPolygons& obstacles,
                                     const std::vector<TimedConfiguration>& trajectory,
                                     const LegMotionSettings& settings) {
  auto legs = legsOfPuppet(puppet);
  if (!legs.isOk()) return legs.status();
  SP_RETURN_IF_ERROR(checkInputs(puppet, *legs, trajectory, settings));

  LegSimulation sim(puppet, *legs, obstacles, trajectory, settings);
  sim.run();

  LegMotion motion;
  LegMotionStats& stats = motion.stats;
  stats.frames = static_cast<long>(trajectory.size());
  long lastStep = -1;  // ticks up to here belong to earlier frames
  std::vector<std::pair<double, double>> previous;
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const TimedConfiguration& in = trajectory[i];
    Configuration q = sim.legsAtTime(in.t, in.q);
    const long step = sim.stepAtTime(in.t);
    bool corrected = false, unresolved = false;
    for (long k = lastStep + 1; k <= step; ++k) corrected |= sim.correctedAt(k), unresolved |= sim.unresolvedAt(k);
    lastStep = std::max(lastStep, step);

    for (size_t l = 0; l < legs->size(); ++l) {
      const Leg& leg = (*legs)[l];
      const int ti = configIndexOfJoint(leg.thigh), si = configIndexOfJoint(leg.shin);
      if (previous.size() <= l) previous.push_back({q[ti], q[si]});
      if (!sim.checker(l).isFree(q)) {  // between two ticks the interpolated pose may touch
        LegSearchResult r = searchFreeLegPose(sim.checker(l), q, previous[l].first, previous[l].second, settings.search);
        sim.tally().add(r);
        corrected = true;
        if (r.found) {
          writeLeg(q, leg, r.thigh, r.shin);
        } else {
          unresolved = true;
          writeLeg(q, leg, in.q[ti], in.q[si]);
        }
      }
      previous[l] = {q[ti], q[si]};
    }
    bool contact = false;
    for (size_t l = 0; l < legs->size(); ++l) contact |= !sim.checker(l).isFree(q);
    if (corrected) ++stats.framesCorrected;
    if (unresolved) stats.framesWithoutFreePose.push_back(static_cast<long>(i));
    if (contact) ++stats.framesWithLegContact;
    motion.frames.push_back({in.t, q});
  }
  const SearchTally& tally = sim.tally();
  stats.searches = tally.searches;
  stats.searchesFound = tally.found;
  stats.collisionChecks = tally.checks;
  stats.maxBfsDepth = tally.maxDepth;
  stats.meanBfsDepth = tally.found > 0 ? static_cast<double>(tally.depthSum) / static_cast<double>(tally.found) : 0.0;
  return motion;
}

nlohmann::json legMotionStatsJson(const LegMotionStats& s) {
  return {{"frames", s.frames},
          {"frames_corrected", s.framesCorrected},
          {"searches", s.searches},
          {"searches_found", s.searchesFound},
          {"mean_bfs_depth", s.meanBfsDepth},
          {"max_bfs_depth", s.maxBfsDepth},
          {"collision_checks", s.collisionChecks},
          {"frames_without_free_pose", s.framesWithoutFreePose},
          {"frames_with_leg_contact", s.framesWithLegContact}};
}


}  // namespace sp
