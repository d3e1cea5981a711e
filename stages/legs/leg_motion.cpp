#include "stages/legs/leg_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>

#include "motion/collision_world.h"
#include "pipeline/kinematics.h"
#include "stages/legs/foot_contact.h"
#include "stages/legs/free_share.h"
#include "stages/legs/ground_stance.h"
#include "stages/legs/ground_surface.h"
#include "stages/legs/swing_fairing.h"

namespace sp {

namespace {

// Both segments of one leg, in world angles.
struct LegState {
  PendulumState thigh, shin;
};

// A swing through a leg's relative joint angles (thigh to pelvis, shin to thigh): each angle
// goes from its lift-off value and angular velocity to the landing pose's and the velocity the
// stance then has (so the leg neither stops at lift-off nor jolts at landing: it swings on as
// the stance moved it and comes down moving as the stance will) in two phases of constant
// angular acceleration, +a then -a (the paper's section 5, dtheta = omega dt + alpha dt^2 / 2 in
// each), the least peak acceleration that joins the two ends; plus a lift of the thigh and a
// fold of the knee that peak at mid-swing and carry the foot over the surface.
struct JointSwing {
  double thigh0 = 0, shin0 = 0, thighRate0 = 0, shinRate0 = 0;  // at lift-off: rad, rad/s
  double thigh1 = 0, shin1 = 0, thighRate1 = 0, shinRate1 = 0;  // at landing
  double duration = 0;  // s
  double thighLift = 0, kneeFold = 0;  // rad added at mid-swing: the thigh forwards, the knee bent further
  // From (p0, v0) to (p1, v1) over the duration at phase u: accelerating by a up to the switch
  // at 1/2 + e of the swing, by -a after it. The velocity at the end gives a (2 e) = v1 - v0 and
  // the angle gives a (1/4 + e - e^2) = p1 - p0 - v0 (in units of the phase): e is the root of
  // the quadratic they make that lies inside the swing (|e| <= 1/2; the other root's is >= 1/2).
  double ease(double p0, double v0, double p1, double v1, double u) const {
    const double V0 = v0 * duration, V1 = v1 * duration;  // rad per unit of phase
    const double h = p1 - p0 - V0, dv = V1 - V0;
    double e = 0;
    if (std::fabs(dv) > 1e-12) {
      const double b = 2 * h - dv, root = std::sqrt(b * b + dv * dv);
      const double e1 = (-b + root) / (2 * dv), e2 = (-b - root) / (2 * dv);
      e = std::fabs(e1) <= std::fabs(e2) ? e1 : e2;
    }
    const double a = std::fabs(e) > 1e-9 ? dv / (2 * e) : 4 * h, at = 0.5 + e;
    if (u <= at) return p0 + V0 * u + 0.5 * a * u * u;
    const double d = u - at;
    return p0 + V0 * at + 0.5 * a * at * at + (V0 + a * at) * d - 0.5 * a * d * d;
  }
  // The shape of the lift and the fold: 16 (u (1 - u))^2, 1 at mid-swing, no speed at the ends
  // (it starts at once, so that the foot clears the surface early in the swing, where a leg
  // swinging forwards from behind the hip would otherwise dig its toe in; 64 (u (1 - u))^3
  // starts too late for that and needed folds whose accelerations were larger).
  static double bump(double u) {
    const double a = u * (1 - u);
    return 16 * a * a;
  }
  // The largest angular acceleration of the thigh or the knee over the swing, rad/s^2 (sampled).
  double peakAcceleration() const {
    constexpr int kSamples = 40;
    const double du = 1.0 / kSamples, dt = du * duration;
    double peak = 0;
    for (int i = 1; i < kSamples; ++i) {
      const auto a = at((i - 1) * du), b = at(i * du), c = at((i + 1) * du);
      peak = std::max({peak, std::fabs(a.first - 2 * b.first + c.first) / (dt * dt),
                       std::fabs(a.second - 2 * b.second + c.second) / (dt * dt)});
    }
    return peak;
  }
  // The relative (thigh, shin) angles at phase u.
  std::pair<double, double> at(double u) const {
    const double b = bump(u);
    return {ease(thigh0, thighRate0, thigh1, thighRate1, u) + thighLift * b,
            ease(shin0, shinRate0, shin1, shinRate1, u) - kneeFold * b};
  }
};

// An offset of a leg's thigh and shin angles that fades out smoothly (smoothstep): how a leg
// settles onto a pose over the puppet's landing time instead of jumping onto it.
struct AngleFade {
  double start = 0;                        // when it began, s
  std::pair<double, double> offset{0, 0};  // the leg's thigh and shin angles less the pose's then, rad

  // Begins at `t` with `leg`'s angles less `pose`'s.
  static AngleFade between(double t, const LegState& leg, const LegState& pose);
  // Adds what is left of the offset at `t` to `leg`; true once it has faded out over `duration`.
  bool applyTo(LegState& leg, double t, double duration) const;
};

// A planted foot's hold moved up by `dy` (down where negative) over a time (smoothstep), x kept.
// At a turn the flip mirrors a foot about the pelvis's vertical, where the surface may be lower
// than under it before: its hold comes down to it after the flip instead of jumping. Where the
// surface will be higher (`rising`), the leg is instead eased before the flip from the pose that
// holds it on the surface now to the one that will hold it on that higher surface (the hold
// itself moves at the flip), so that the foot is never under either surface.
struct HoldShift {
  double start = 0, duration = 0;  // s
  double dy = 0;                   // m, the whole shift
  double applied = 0;              // m, the part of it already added to the hold (not rising)
  bool rising = false;             // before the flip: the leg eased towards its pose on the next facing's surface
  // The share of the shift due by time t (smoothstep).
  double shareAt(double t) const {
    const double u = duration > 0 ? std::clamp((t - start) / duration, 0.0, 1.0) : 1.0;
    return u * u * (3 - 2 * u);
  }
};

// Whether a foot holds the surface, and where; a lifted foot's step towards its next hold.
struct FootState {
  bool planted = false;
  bool stepping = false;            // lifted and carried by the swing towards `to`
  Eigen::Vector2d anchor{0, 0};     // planted: the world point under the sole's middle (x held by friction)
  Eigen::Vector2d from{0, 0}, to{0, 0};  // stepping: the sole's middle at lift-off and where it lands
  double liftTime = 0, swingTime = 0;    // stepping: when it lifted and how long the swing takes, s
  double clearance = 0;             // stepping: how high the sole's middle rises over the straight line, m
  bool jointSwing = false;          // stepping: the leg swings through its angles (below), not its foot along a path
  bool overEdge = false;            // stepping: over a riser or a rock's side (liftOverEdge)
  JointSwing swing;                 // jointSwing: the swing's angles, relative, from lift-off to landing
  bool settling = false;            // a free leg come down on the surface, settling onto `anchor`
  AngleFade settle;                 // settling: from where it touched onto the planted pose
  std::optional<AngleFade> rest;    // planted by a step whose path ended above where the foot rests: onto that rest
  int pivot = -1;                   // planted on a tilted sole: the foot point it rests on (index in footPoints_); -1 flat
  Eigen::Vector2d pivotAt{0, 0};    // that point's world position, held by friction while the foot rolls about it
  std::optional<HoldShift> shift;   // planted across a turn: its hold (or, rising, its leg) moving to where the flip puts it
};

constexpr double kFootGap = 0.002;  // m: a planted sole rests this far above the surface
constexpr double kStepClearance = 0.03;  // m: a stepping foot lifts its sole this far over the surface
constexpr long kLandingLead = 5;        // internal steps: a step lands this long before the other foot would have to let go
constexpr double kFootDepth = 0.04;     // m: the shin outline's points this far over its sole are the foot's
constexpr double kSettleDepth = 0.008;   // m: the farthest a held foot comes down below its anchor's level to rest on a falling surface
constexpr double kEdgeTolerance = 0.01;  // m: a surface this far off straight under a sole has an edge there
constexpr double kEdgeSetBack = 0.03;    // m: a step's toe comes down at least this far short of an edge ahead of it
constexpr double kEdgeProbe = 0.002;     // m: the spacing of the looks for an edge (the set-back's, a riser's)
constexpr double kRestLookUp = 0.05;     // m: how far above a foot point the surface under it is looked for (heightAbove)
constexpr double kEdgeClearance = 0.02;  // m: a landing foot keeps this far from an edge either side of it
constexpr double kEdgeRetreat = 0.15;    // m: the farthest a landing is moved back (or on up a riser) to keep the foot off an edge
constexpr long kRateSpan = 10;        // internal steps over which a swing's end rates are taken (10 ms)
constexpr double kSwingClearance = 0.005;     // m: how far a joint-space swing keeps the foot over the surface at mid-swing
constexpr int kSwingSamples = 10;             // poses of a planned joint-space swing checked for clearance
constexpr int kEdgeSamples = 40;              // ... and of one over an edge, and of its path's lift (liftOverEdge)
constexpr double kEdgeLift = 0.15;            // m: the most a step over an edge lifts its foot over the straight line
constexpr double kShortestJointSwing = 0.5;   // of the leg's half period: a shorter swing follows its foot's path
constexpr long kHopLengthening = 20;  // internal steps a hop's swing is lengthened by at a time (raiseOverRiser)
constexpr long kBodyCheckEvery = 40;    // internal steps between the body checks of a hop's rise
constexpr int kHopBisections = 8;       // halvings of the share of a hop's rise that keeps the body free
constexpr long kStopEvery = 50;       // internal steps between looks at settings.stop (50 ms of simulated time)

// The minimum-jerk ease 10u^3 - 15u^4 + 6u^5: from 0 to 1 over the phase u with no speed and no
// acceleration at either end (a step's way along its path).
double minimumJerk(double u) { return u * u * u * (10 - 15 * u + 6 * u * u); }

// Wraps an angle near `reference` (within pi).
double near(double angle, double reference) { return reference + std::remainder(angle - reference, 2 * M_PI); }

AngleFade AngleFade::between(double t, const LegState& leg, const LegState& pose) {
  return {t, {leg.thigh.angle - near(pose.thigh.angle, leg.thigh.angle), leg.shin.angle - near(pose.shin.angle, leg.shin.angle)}};
}

bool AngleFade::applyTo(LegState& leg, double t, double duration) const {
  const double u = std::clamp((t - start) / duration, 0.0, 1.0);
  const double fade = 1 - u * u * (3 - 2 * u);
  leg.thigh.angle += fade * offset.first;
  leg.shin.angle += fade * offset.second;
  return u >= 1;
}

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

// A run of frames facing one way, seen in the puppet's own frame: x' = sign * x + offset. The
// offsets keep x' continuous at each turn, so a turn is no jump for the pendulums or the feet;
// the obstacles are mapped the same way.
struct FacingSegment {
  double startTime = 0;  // s, the first frame's
  int sign = 1;
  double offset = 0;
  NamedPolygons obstacles;  // in the segment's frame
  double own(double x) const { return sign * x + offset; }
};

// The segments of `frames` by their facings (empty: one segment facing right).
std::vector<FacingSegment> facingSegments(const std::vector<TimedConfiguration>& frames, const std::vector<int>& facings,
                                          const NamedPolygons& obstacles) {
  std::vector<FacingSegment> segments;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int sign = i < facings.size() && facings[i] < 0 ? -1 : 1;
    if (!segments.empty() && segments.back().sign == sign) continue;
    FacingSegment seg;
    seg.startTime = frames[i].t;
    seg.sign = sign;
    seg.offset = segments.empty() ? 0.0 : segments.back().own(frames[i].q[0]) - sign * frames[i].q[0];
    segments.push_back(seg);
  }
  if (segments.empty()) segments.push_back({});
  for (FacingSegment& seg : segments)
    for (const auto& [name, polygon] : obstacles) {
      Polygon mapped = seg.sign < 0 ? Polygon(polygon.rbegin(), polygon.rend()) : polygon;
      for (Eigen::Vector2d& p : mapped) p.x() = seg.own(p.x());
      seg.obstacles.push_back({name, mapped});
    }
  return segments;
}

// The segment a time falls in.
size_t segmentAt(const std::vector<FacingSegment>& segments, double t) {
  size_t s = 0;
  while (s + 1 < segments.size() && segments[s + 1].startTime <= t + 1e-9) ++s;
  return s;
}

// Output-frame bookkeeping of the searches.
struct SearchTally {
  long searches = 0, found = 0, checks = 0, proven = 0, depthSum = 0;
  int maxDepth = 0;
  void add(const LegSearchResult& r) {
    ++searches;
    checks += r.checks;
    proven += r.proven;
    if (!r.found) return;
    ++found;
    depthSum += r.depth;
    maxDepth = std::max(maxDepth, r.depth);
  }
};

// A leg that touches an obstacle in q, put where it may be: stopped where it first touched on
// its way from `from` (an inelastic contact) when the settings say so, else at the breadth-first
// search's nearest free pose (tallied). Nothing when neither finds one.
std::optional<std::pair<double, double>> freeLegPose(const LegCollisionChecker& checker, const Configuration& q,
                                                     const std::pair<double, double>& from,
                                                     const LegMotionSettings& settings, LegSearchMemory& memory,
                                                     SearchTally& tally) {
  if (settings.stopAtContact)
    if (auto stop = stopAtContact(checker, q, from.first, from.second)) return stop;
  LegSearchResult r = searchFreeLegPose(checker, q, from.first, from.second, settings.search, &memory);
  tally.add(r);
  if (!r.found) return std::nullopt;
  return std::make_pair(r.thigh, r.shin);
}

// The (thigh lift, knee fold) pairs a joint-space swing may take, 2° apart, the thigh from -20°
// to 50°, the knee from -10° to 50°, the smallest first (the tie-break among equally smooth ones).
const std::vector<std::pair<double, double>>& swingFolds() {
  static const std::vector<std::pair<double, double>> folds = [] {
    std::vector<std::pair<double, double>> f;
    for (int a = -10; a <= 25; ++a)
      for (int b = -5; b <= 25; ++b) f.push_back({2 * a * M_PI / 180, 2 * b * M_PI / 180});
    std::stable_sort(f.begin(), f.end(), [](const auto& x, const auto& y) {
      return std::hypot(x.first, x.second) < std::hypot(y.first, y.second);
    });
    return f;
  }();
  return folds;
}

// The fixed-step simulation of all legs along the sampled trajectory.
class LegSimulation {
 public:
  LegSimulation(const Puppet& puppet, const std::vector<Leg>& legs, const std::vector<FacingSegment>& segments,
                const std::vector<TimedConfiguration>& trajectory, const LegMotionSettings& settings,
                const std::vector<KeyFrame>& keys)
      : puppet_(puppet), kinematics_(puppet), legs_(legs), sampler_(trajectory), settings_(settings),
        segments_(segments), keys_(keys) {
    for (const FacingSegment& seg : segments_) {
      surfaces_.push_back(std::make_unique<GroundSurface>(settings.footContact ? seg.obstacles : NamedPolygons{}));
      checkers_.emplace_back();
      for (const Leg& leg : legs_)
        checkers_.back().push_back(std::make_unique<LegCollisionChecker>(seg.obstacles, puppet, leg));
    }
    surface_ = surfaces_.front().get();
    for (const Leg& leg : legs_) {
      soles_.push_back(soleOfShin(puppet.joint(leg.shin)));
      footPoints_.emplace_back();
      for (const Eigen::Vector2d& p : puppet.joint(leg.shin).part.outline)
        if (p.y() <= soles_.back().heel.y() + kFootDepth) footPoints_.back().push_back(p);
    }
    feet_.assign(legs_.size(), FootState{});
    memory_.resize(legs_.size());
    const double h = settings_.internalStep;
    steps_ = static_cast<long>(std::ceil((sampler_.endTime() - sampler_.startTime()) / h - 1e-9));
    steps_ = std::max(steps_, 0L);
    base_.reserve(static_cast<size_t>(steps_ + 3));
    for (long k = -1; k <= steps_ + 1; ++k) base_.push_back(sampler_.at(timeOfStep(k)));
    raised_.assign(base_.size(), 0.0);
    bodies_.resize(segments_.size());
    keyStepped_.assign(keys_.size(), 0);
    history_.assign(legs_.size(), std::vector<LegState>(static_cast<size_t>(steps_ + 1)));
    correctedAt_.assign(static_cast<size_t>(steps_ + 1), 0);
    plantedAt_.assign(static_cast<size_t>(steps_ + 1), 0);
    unresolvedAt_.assign(static_cast<size_t>(steps_ + 1), 0);
  }

  // Runs the pendulums over the whole trajectory; false when settings.stop asked it to stop.
  bool run() {
    enterSegmentAt(0);
    for (size_t l = 0; l < legs_.size(); ++l) {
      startLeg(l);
      if (feet_[l].planted) plantedAt_[0] |= 1 << l;
    }
    correctAtTick(0);
    for (long k = 0; k < steps_; ++k) {
      const size_t before = segment_;
      enterSegmentAt(k + 1);
      if (segment_ != before) reseatFeet(*surfaces_[before], timeOfStep(k));
      raiseFeetBeforeTurn(k);
      for (size_t l = 0; l < legs_.size(); ++l) {
        history_[l][static_cast<size_t>(k + 1)] = advanceLeg(l, k);
        if (feet_[l].planted) plantedAt_[static_cast<size_t>(k + 1)] |= 1 << l;
      }
      if ((k + 1) % settings_.contactEvery == 0) correctAtTick(k + 1);
      if (k % kStopEvery == 0 && settings_.stop && settings_.stop()) return false;
    }
    return true;
  }
  long footfalls() const { return footfalls_; }
  long liftoffs() const { return liftoffs_; }

  // The legs at an output time, before any output correction: world angles interpolated
  // between the internal steps around t, as relative angles under the frame's pelvis angle.
  Configuration legsAtTime(double t, Configuration q) const {
    const auto [k, k1, f] = stepsAround(t);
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

  // How far the simulation raised the pelvis over the trajectory's at time t (raiseOverRiser), m.
  double raisedAt(double t) const {
    const auto [k, k1, f] = stepsAround(t);
    return (1 - f) * raised_[static_cast<size_t>(k + 1)] + f * raised_[static_cast<size_t>(k1 + 1)];
  }

  // The simulated legs at time t under the trajectory's own pelvis there.
  Configuration legsAt(double t) const { return legsAtTime(t, sampler_.at(t)); }

  // The last internal step at or before time t.
  long stepAtTime(double t) const {
    const double u = (t - sampler_.startTime()) / settings_.internalStep;
    return std::clamp(static_cast<long>(std::floor(u + 1e-6)), -1L, steps_);
  }
  bool correctedAt(long k) const { return correctedAt_[static_cast<size_t>(k)] != 0; }
  bool unresolvedAt(long k) const { return unresolvedAt_[static_cast<size_t>(k)] != 0; }
  // The legs whose foot is planted at step k (bit l for leg l).
  int plantedAt(long k) const { return plantedAt_[static_cast<size_t>(std::clamp(k, 0L, steps_))]; }
  // The collision checker of leg l for the frame at time t (its facing segment's obstacles).
  const LegCollisionChecker& checker(size_t l, double t) const { return *checkers_[segmentAt(segments_, t)][l]; }
  SearchTally& tally() { return tally_; }

 private:
  // The internal steps k <= t < k1 around time t (clamped to the simulation) and t's share of
  // the way from k to k1.
  std::tuple<long, long, double> stepsAround(double t) const {
    const double u = (t - sampler_.startTime()) / settings_.internalStep;
    const long k = std::clamp(static_cast<long>(std::floor(u + 1e-6)), 0L, steps_);
    const double f = k == steps_ ? 0.0 : std::clamp(u - static_cast<double>(k), 0.0, 1.0);
    return {k, std::min(k + 1, steps_), f};
  }
  double timeOfStep(long k) const { return sampler_.startTime() + static_cast<double>(k) * settings_.internalStep; }
  // The first internal step at or after time t.
  long stepOfTime(double t) const {
    return static_cast<long>(std::ceil((t - sampler_.startTime()) / settings_.internalStep - 1e-6));
  }
  // Makes the surface and the checkers those of the segment of step k.
  void enterSegmentAt(long k) {
    segment_ = segmentAt(segments_, timeOfStep(k));
    surface_ = surfaces_[segment_].get();
  }
  const Configuration& baseAt(long k) const { return base_[static_cast<size_t>(k + 1)]; }
  // The collision world of the body above the legs in the current segment.
  const CollisionWorld& bodyWorld() {
    auto& world = bodies_[segment_];
    if (!world) world = std::make_unique<CollisionWorld>(segments_[segment_].obstacles, bodyOnlyPuppet(puppet_));
    return *world;
  }

  const Joint& thighOf(size_t l) const { return puppet_.joint(legs_[l].thigh); }
  const Joint& shinOf(size_t l) const { return puppet_.joint(legs_[l].shin); }
  Eigen::Vector2d hipAt(long k, size_t l) const { return kinematics_.pivotWorld(baseAt(k), legs_[l].thigh); }
  Eigen::Vector2d cornerOf(size_t l, bool toe) const { return toe ? soles_[l].toe : soles_[l].heel; }
  // World position of a sole corner with the leg at world angles s, pelvis at step k.
  Eigen::Vector2d cornerWorld(size_t l, long k, const LegState& s, bool toe) const {
    return solePointWorld(hipAt(k, l), shinOf(l).pivot, cornerOf(l, toe), s.thigh.angle, s.shin.angle);
  }
  // World position of a point of the shin (shin frame) with the leg at world angles s, pelvis at step k.
  Eigen::Vector2d shinPointWorld(size_t l, long k, const LegState& s, const Eigen::Vector2d& p) const {
    return solePointWorld(hipAt(k, l), shinOf(l).pivot, p, s.thigh.angle, s.shin.angle);
  }
  // The foot point of leg l nearest the surface, but `except`: its index and its height over the surface.
  std::pair<int, double> lowestFootPoint(size_t l, long k, const LegState& s, int except = -1) const {
    std::pair<int, double> lowest{-1, std::numeric_limits<double>::infinity()};
    for (size_t i = 0; i < footPoints_[l].size(); ++i) {
      if (static_cast<int>(i) == except) continue;
      const double c = heightAbove(shinPointWorld(l, k, s, footPoints_[l][i]));
      if (c < lowest.second) lowest = {static_cast<int>(i), c};
    }
    return lowest;
  }
  // How high a world point is above the surface under it (infinite when nothing is under it).
  double heightAbove(const Eigen::Vector2d& p) const {
    auto h = surface_->heightBelow(p.x(), p.y() + kRestLookUp);
    return h ? p.y() - *h : std::numeric_limits<double>::infinity();
  }

  // The leg at step 0: a key frame's leg angles where the first one names them (else hanging
  // straight down), planted where a sole corner then rests on the surface, or standing on it
  // with the heel under the hip when the surface is within the leg's reach.
  void startLeg(size_t l) {
    const Leg& leg = legs_[l];
    const Configuration& q0 = baseAt(0);
    const double theta = q0[2];
    double thigh = clampToLimits(thighOf(l), -theta);
    double shin = clampToLimits(shinOf(l), -(theta + thigh));
    bool keyed = false;
    if (!keys_.empty() && std::fabs(keys_.front().time - sampler_.startTime()) < 1e-9) {
      const auto& kq = keys_.front().q;
      if (kq[static_cast<size_t>(configIndexOfJoint(leg.thigh))]) thigh = *kq[static_cast<size_t>(configIndexOfJoint(leg.thigh))], keyed = true;
      if (kq[static_cast<size_t>(configIndexOfJoint(leg.shin))]) shin = *kq[static_cast<size_t>(configIndexOfJoint(leg.shin))], keyed = true;
    }
    LegState s = legAt(theta, 0, thigh, shin);
    FootState& foot = feet_[l];
    if (settings_.footContact && !surface_->empty()) {
      const Eigen::Vector2d hip = hipAt(0, l);
      auto ground = surface_->heightBelow(hip.x(), hip.y() - 0.05);
      const double lowest = std::min(heightAbove(cornerWorld(l, 0, s, false)), heightAbove(cornerWorld(l, 0, s, true)));
      if (keyed && lowest <= 0.01) {  // a key frame's legs whose foot is on the surface: it holds there
        foot.planted = true;
        foot.anchor = soleMiddleWorld(l, 0, s);
        foot.anchor.y() = std::min(cornerWorld(l, 0, s, false).y(), cornerWorld(l, 0, s, true).y());
      } else if (ground && (!keyed || lowest < 0)) {  // standing under the hip, if the leg reaches
        LegState standing = s;
        foot.anchor = {hip.x() + soleMiddle(l).x(), *ground + kFootGap};
        if (plantedLeg(l, 0, foot, s, standing)) {
          s = standing;
          foot.planted = true;
        }
      }
    }
    history_[l][0] = s;
    auto [rt, rs] = relativeAngles(s, theta);
    previousTick_.push_back({rt, rs});
  }

  Eigen::Vector2d soleMiddle(size_t l) const { return 0.5 * (soles_[l].heel + soles_[l].toe); }
  Eigen::Vector2d soleMiddleWorld(size_t l, long k, const LegState& s) const {
    return solePointWorld(hipAt(k, l), shinOf(l).pivot, soleMiddle(l), s.thigh.angle, s.shin.angle);
  }

  // The leg at step k with the sole's middle over `x` at height `y` or, where the sole is
  // tilted, raised until no point of the foot comes nearer than the foot gap to the level `y`
  // or to the surface under it (the rigid sole rocks like a curved one). `rest`: a held foot,
  // raised or lowered (at most kSettleDepth below that level: a falling slope) until its
  // lowest point rests the foot gap over the surface. False when the hip is out of reach.
  bool legOnto(size_t l, long k, double x, double y, const LegState& previous, LegState& out, bool rest = false) const {
    const Eigen::Vector2d hip = hipAt(k, l);
    const double surfaceY = y - kFootGap;
    const double level = rest ? surfaceY - kSettleDepth : surfaceY;  // the plane no foot point comes nearer than the gap
    double lift = 0;
    LegReach r;
    for (int i = 0; i < 6; ++i) {
      r = reachPoint(hip, shinOf(l).pivot, soleMiddle(l), {x, y + lift});
      LegState probe;
      probe.thigh.angle = r.thigh, probe.shin.angle = r.shin;
      double low = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& p : footPoints_[l]) {  // over the plane at the target and over the surface itself
        const Eigen::Vector2d w = shinPointWorld(l, k, probe, p);
        low = std::min({low, heightAbove(w), w.y() - level});
      }
      const double deficit = kFootGap - low;
      if (rest ? std::fabs(deficit) <= 1e-5 || !std::isfinite(deficit) : deficit <= 1e-5) break;
      lift += deficit;
    }
    out.thigh.angle = near(r.thigh, previous.thigh.angle);
    out.shin.angle = near(r.shin, previous.shin.angle);
    return r.reached;
  }

  // The planted leg at step k: the sole's middle over its anchor (static friction holds x);
  // `rest`: resting on the surface (see legOnto).
  bool plantedLeg(size_t l, long k, const FootState& foot, const LegState& previous, LegState& out, bool rest = false) const {
    return legOnto(l, k, foot.anchor.x(), foot.anchor.y(), previous, out, rest);
  }

  // The planted leg at step k as friction holds it: a foot lying flat keeps its sole's middle
  // over the anchor; once the body tilts it onto one point (a toe-down sole on its toe), the
  // foot rolls about that point, which stays where it touched (a held point does not slide),
  // onto the next point that comes down, until it lies on two and is held by its middle again.
  void holdFoot(size_t l, long k, FootState& foot, const LegState& previous, LegState& out) const {
    // The leg with foot point i at `at`; false when out of reach.
    auto rollAbout = [&](int i, const Eigen::Vector2d& at, LegState& rolled) {
      const LegReach r = reachPoint(hipAt(k, l), shinOf(l).pivot, footPoints_[l][static_cast<size_t>(i)], at);
      rolled.thigh.angle = near(r.thigh, previous.thigh.angle);
      rolled.shin.angle = near(r.shin, previous.shin.angle);
      return r.reached;
    };
    constexpr double kTolerance = 1e-4;
    if (foot.pivot >= 0) {
      LegState rolled;
      if (rollAbout(foot.pivot, foot.pivotAt, rolled)) {
        const auto [next, gap] = lowestFootPoint(l, k, rolled, foot.pivot);
        if (gap > kFootGap - kTolerance) {
          out = rolled;
          foot.anchor.x() = soleMiddleWorld(l, k, rolled).x();
          return;
        }
        // Another point comes down where it touches: the foot rolls on over it.
        Eigen::Vector2d at = shinPointWorld(l, k, rolled, footPoints_[l][static_cast<size_t>(next)]);
        at.y() += kFootGap - gap;
        LegState over;
        if (rollAbout(next, at, over) && lowestFootPoint(l, k, over, next).second > kFootGap - kTolerance) {
          foot.pivot = next;
          foot.pivotAt = at;
          out = over;
          foot.anchor.x() = soleMiddleWorld(l, k, over).x();
          return;
        }
        foot.anchor.x() = soleMiddleWorld(l, k, rolled).x();  // on two points: flat, held by its middle again
      }
      foot.pivot = -1;
    }
    plantedLeg(l, k, foot, previous, out, true);
    const auto [lowest, gap] = lowestFootPoint(l, k, out);
    if (lowest >= 0 && gap <= 2 * kFootGap && lowestFootPoint(l, k, out, lowest).second > gap + 1e-3) {  // on one point
      foot.pivot = lowest;
      foot.pivotAt = shinPointWorld(l, k, out, footPoints_[l][static_cast<size_t>(lowest)]);
    }
  }

  // The time a leg of this puppet takes to swing through: half the period of a pendulum as
  // long as the leg (hip to sole), pi sqrt(L / g).
  double swingDuration(size_t l) const {
    const double length = shinOf(l).pivot.norm() + soleMiddle(l).norm();
    return M_PI * std::sqrt(length / settings_.gravity.norm());
  }

  // The farthest a planted foot's sole middle may be from the hip: the leg's full reach less a
  // small margin, so that the foot is let go (stepped off) before the leg would have to stretch
  // past it (a leg pointing at an anchor it cannot reach drags the foot: a slip).
  // The leg never holds or lands at full stretch: there the knee's angle turns infinitely fast
  // with the hip's distance (a kink of the leg as the foot lands or lets go), so a foot holds
  // only as far as the leg reaches with the knee bent by at least kHoldBend.
  double holdReach(size_t l) const { return sp::holdReach(shinOf(l)); }
  // Whether a sole of leg l at `hold` is within hold reach of its hip at step k.
  bool holdsAt(size_t l, const Eigen::Vector2d& hold, long k) const { return (hold - hipAt(k, l)).norm() <= holdReach(l); }
  // Whether leg l's planted anchor is within hold reach of its hip at step k.
  bool holds(size_t l, long k) const { return holdsAt(l, feet_[l].anchor, k); }

  // The nearest a planted foot's sole middle may come to the hip: the leg's reach with the
  // knee folded to kFoldMargin short of its stop (nearer, the knee would pass its stop and the
  // stop would drag the foot).
  double foldReach(size_t l) const { return sp::foldReach(shinOf(l)); }
  // Whether leg l's planted foot at step k is nearer its hip than the folded knee allows.
  bool tooFolded(size_t l, long k) const { return (feet_[l].anchor - hipAt(k, l)).norm() < foldReach(l); }

  // Where a later key frame names this leg's angles, the foot steps to where that pose puts
  // it, so that it stands there when the key frame comes (rather than being dragged there):
  // leg 0 first, then leg 1, each a shortest swing, landing before the key frame. True when
  // it stepped at step k.
  bool keyStep(size_t l, long k) {
    if (legs_.size() != 2 || !feet_[1 - l].planted) return false;
    const long swing = keySwing();
    for (size_t ki = 0; ki < keys_.size(); ++ki) {
      const long kk = std::min(steps_, stepOfTime(keys_[ki].time));
      if (k != kk - kLandingLead - static_cast<long>(legs_.size() - l) * (swing + kLandingLead) || (keyStepped_[ki] >> l & 1))
        continue;  // (checked first: this runs at every internal step of a planted leg)
      long at = 0;
      const auto target = keyFoothold(l, keys_[ki], at);
      if (!target) continue;
      if ((*target - feet_[l].anchor).norm() < 0.005 || !holdsAt(l, *target, kk)) return false;
      keyStepped_[ki] |= 1 << l;
      startStep(l, k, target->x() >= feet_[l].anchor.x() ? 1 : -1, &*target, swing);
      return true;
    }
    return false;
  }
  // The swing of a key step: the puppet's min_swing, at least 0.2 s (internal steps).
  long keySwing() const {
    return std::max(1L, static_cast<long>(std::lround(std::max(puppet_.contact.minSwing, 0.2) / settings_.internalStep)));
  }
  // Where key frame `key` puts leg l's foot (its sole's middle, the lower sole corner's height,
  // on the surface), with kk its internal step; nothing where it names no angle of this leg (or
  // is the first frame's) or no surface is under that pose.
  std::optional<Eigen::Vector2d> keyFoothold(size_t l, const KeyFrame& key, long& kk) const {
    const auto& thigh = key.q[static_cast<size_t>(configIndexOfJoint(legs_[l].thigh))];
    const auto& shin = key.q[static_cast<size_t>(configIndexOfJoint(legs_[l].shin))];
    if (!thigh || !shin || key.time <= sampler_.startTime() + 1e-9) return std::nullopt;
    kk = std::min(steps_, stepOfTime(key.time));
    const LegState pose = legAt(baseAt(kk)[2], 0, *thigh, *shin);
    Eigen::Vector2d target = soleMiddleWorld(l, kk, pose);
    target.y() = std::min(cornerWorld(l, kk, pose, false).y(), cornerWorld(l, kk, pose, true).y());
    auto under = surface_->heightBelow(target.x(), target.y() + 0.05);
    if (!under) return std::nullopt;
    target.y() = std::max(target.y(), *under + kFootGap);
    return target;
  }
  // A step of leg l from step k that would land (`swing` steps later) after the key steps
  // before a key frame could begin (both legs' key swings, one after the other) lands where
  // that key frame puts the foot instead, by the time its own key step would have, if the leg
  // holds there then and at the key frame: the key step it would have missed (the other foot
  // was still swinging at its start), so the foot does not slide onto the key pose as the key
  // frame's angles are blended in. True when it does (target and swing set).
  bool keyLanding(size_t l, long k, long& swing, Eigen::Vector2d& target) {
    if (legs_.size() != 2) return false;
    const long keySteps = keySwing() + kLandingLead;
    for (size_t ki = 0; ki < keys_.size(); ++ki) {
      long kk = 0;
      const auto hold = keyFoothold(l, keys_[ki], kk);
      if (!hold || (keyStepped_[ki] >> l & 1) || k >= kk || k + swing <= kk - kLandingLead - 2 * keySteps) continue;
      long otherKk = 0;
      const bool otherPending = keyFoothold(1 - l, keys_[ki], otherKk) && (keyStepped_[ki] >> (1 - l) & 1) == 0;
      const long land = std::min(k + swing, kk - kLandingLead - (otherPending ? keySteps : 0));
      if (land - k < keySwing() || !holdsAt(l, *hold, land) || !holdsAt(l, *hold, kk)) continue;
      keyStepped_[ki] |= 1 << l;
      swing = land - k;
      target = *hold;
      return true;
    }
    return false;
  }


  // Moves a held foot's hold (its anchor and the point it rolls about) up by dy.
  static void raiseHold(FootState& foot, double dy) {
    foot.anchor.y() += dy;
    foot.pivotAt.y() += dy;
  }
  // Adds to a held foot's hold what its (not rising) shift has come to by time t.
  static void advanceShift(FootState& foot, double t) {
    if (!foot.shift || foot.shift->rising) return;
    const double due = foot.shift->dy * foot.shift->shareAt(t);
    raiseHold(foot, due - foot.shift->applied);
    foot.shift->applied = due;
    if (t >= foot.shift->start + foot.shift->duration - 1e-12) foot.shift.reset();
  }
  // How much higher the surface `to` is than `from` under a held foot (the point it rests on),
  // in the same own frame.
  double surfaceRiseUnder(const FootState& foot, const GroundSurface& from, const GroundSurface& to) const {
    const Eigen::Vector2d at = foot.pivot >= 0 ? foot.pivotAt : foot.anchor;
    const double before = from.heightOr(at.x(), at.y() + 0.05, at.y());
    return to.heightOr(at.x(), at.y() + 0.05, before) - before;
  }
  // Ahead of a turn at most settings.turnEase away (from step k + 1 on), a held foot whose
  // mirrored place will be on higher surface starts easing towards the pose that holds it there.
  void raiseFeetBeforeTurn(long k) {
    if (segment_ + 1 >= segments_.size() || !(settings_.turnEase > 0)) return;
    const double now = timeOfStep(k), flip = segments_[segment_ + 1].startTime;
    if (timeOfStep(k + 1) < flip - settings_.turnEase || timeOfStep(k + 1) >= flip) return;
    for (FootState& foot : feet_) {
      if (!foot.planted || foot.shift) continue;
      const double dy = surfaceRiseUnder(foot, *surface_, *surfaces_[segment_ + 1]);
      if (dy > 1e-6) foot.shift = HoldShift{now, flip - now, dy, 0, true};
    }
  }
  // A held leg rising ahead of a turn (holdFoot has put it on the surface now, `next`): eased
  // towards the pose the flip will hold it in, its hold raised onto the next facing's surface.
  void easeTowardsTurn(size_t l, long k, const FootState& foot, const LegState& now, LegState& next) {
    FootState mirrored = foot;
    mirrored.shift.reset();
    raiseHold(mirrored, foot.shift->dy);
    const GroundSurface* current = surface_;
    surface_ = surfaces_[segment_ + 1].get();
    LegState there = next;
    holdFoot(l, k + 1, mirrored, now, there);
    surface_ = current;
    const double w = foot.shift->shareAt(timeOfStep(k + 1));
    next.thigh.angle += w * (near(there.thigh.angle, next.thigh.angle) - next.thigh.angle);
    next.shin.angle += w * (near(there.shin.angle, next.shin.angle) - next.shin.angle);
  }

  // At a turn the puppet flips about the vertical through its pelvis: a planted foot comes
  // down where its mirrored sole now is, raised or lowered by the difference of the surface
  // under it (`was`: the surface before the turn, in the same own frame), at time t: where the
  // surface is higher, at once (its leg eased there before the flip); where lower, it comes
  // down onto it over settings.turnEase (turnEase 0: at once).
  void reseatFeet(const GroundSurface& was, double t) {
    for (FootState& foot : feet_) {
      foot.shift.reset();
      if (!foot.planted && !foot.settling) continue;
      const double dy = surfaceRiseUnder(foot, was, *surface_);
      if (dy >= 0 || !(settings_.turnEase > 0)) {
        raiseHold(foot, dy);
      } else {
        foot.shift = HoldShift{t, settings_.turnEase, dy, 0, false};
      }
    }
  }

  // Where leg l's foot lifting at step k (from its anchor) lands after `swing` steps: ahead of
  // where the hip will then be (`hipThen`), at the friction cone's lean, within reach, short of
  // an edge, or `target`; up on a high riser's tread (`riserEdge` then set to its edge's x) or
  // clear of edges.
  Eigen::Vector2d landingOf(size_t l, long k, long swing, double forwards, const Eigen::Vector2d* target,
                            Eigen::Vector2d& hipThen, std::optional<double>& riserEdge) const {
    const FootState& foot = feet_[l];
    const long landStep = std::min(steps_ + 1, k + swing);
    hipThen = hipAt(landStep, l);
    const double reach = holdReach(l) - kReachMargin;
    // The farthest point ahead, up to the friction cone's lean, whose surface the leg reaches.
    auto surfaceAt = [&](double x) {
      return surface_->heightOr(x, hipThen.y() - 0.05, foot.anchor.y() - kFootGap) + kFootGap;
    };
    double landX = hipThen.x(), landY = surfaceAt(landX);
    for (double ahead = 0; ahead <= 0.5; ahead += 0.002) {
      const double x = hipThen.x() + forwards * ahead, y = surfaceAt(x);
      const double dy = hipThen.y() - y;
      if (ahead > puppet_.contact.friction * dy || std::hypot(ahead, dy) > reach) break;
      landX = x, landY = y;
    }
    // A toe set down at an edge, a tread's nose falling away ahead or a riser rising, hooks on
    // the nose and hangs over the tread below, or is lifted onto the tread above as the foot
    // comes to rest (a toe-down sole rests farther forward than it lifted): the step lands
    // short of the edge, its toe kEdgeSetBack behind it, the whole sole on its own tread. (An
    // edge: the surface jumps by more than kEdgeTolerance between neighbouring probes, a step's
    // face, not a rock's slanting side; a riser higher than kRestLookUp is a wall the toe stops at.)
    double before = landY;
    for (double d = kEdgeProbe; d <= kEdgeSetBack + 1e-9; d += kEdgeProbe) {
      const double here = surfaceAt(landX + forwards * d), jump = here - before;
      before = here;
      if (std::fabs(jump) <= kEdgeTolerance) continue;
      if (jump > kRestLookUp + 1e-6) break;
      const double x = landX + forwards * (d - kEdgeSetBack);
      if (std::fabs(surfaceAt(x) - landY) <= kEdgeTolerance) landX = x, landY = surfaceAt(x);
      break;
    }
    Eigen::Vector2d to{landX, landY};
    if (target) {
      to = *target;
    } else {
      // A toe-down sole lands on its toe and rolls about it: the friction cone's lean is the
      // toe's, so the toe comes down where the middle was to, the middle that much behind,
      // unless the sole would then span an edge (a riser, a rock's side) it could not lie on.
      const LegState& lifting = history_[l][static_cast<size_t>(k)];
      const Eigen::Vector2d middle = soleMiddleWorld(l, k, lifting);
      const double lead = cornerWorld(l, k, lifting, true).x() - middle.x();
      const double back = cornerWorld(l, k, lifting, false).x() - middle.x();
      const double x = landX - lead, y = surfaceAt(x);
      const double heelY = surfaceAt(x + back), toeY = surfaceAt(x + lead);
      const bool even = std::fabs(heelY + (toeY - heelY) * back / (back - lead) - y) < kEdgeTolerance;
      if (forwards * lead > 0 && even) to = {x, y};
      if (!settings_.highRiserSteps) {
      } else if (auto up = overRiser(l, hipThen, to, forwards, reach, surfaceAt, riserEdge)) {
        to = *up;
      } else {
        to = clearOfEdges(l, to, forwards, hipThen, surfaceAt);
      }
    }
    return to;
  }

  // Lifts leg l's foot at step k into a step towards `forwards` (+1 or -1 along x). The swing
  // takes half a pendulum period, shortened (never below the puppet's min_swing) so that it
  // lands before the other foot, if it holds the body meanwhile, leaves its leg's reach. It
  // lands where the hip will then be, ahead of it at the friction cone's lean (a foot placed
  // farther would slip at once), within reach.
  void startStep(size_t l, long k, double forwards, const Eigen::Vector2d* target = nullptr, long forcedSwing = 0) {
    const double h = settings_.internalStep;
    FootState& foot = feet_[l];
    const long longest = std::max(1L, static_cast<long>(std::lround(swingDuration(l) / h)));
    const long shortest = std::max(1L, static_cast<long>(std::lround(puppet_.contact.minSwing / h)));
    long swing = std::max(longest, shortest);
    const size_t other = 1 - l;
    if (legs_.size() == 2 && (feet_[other].planted || feet_[other].stepping)) {
      // The other foot holds from now (planted) or from its landing (stepping) until the body
      // carries its hold out of reach: this one lands before then.
      const FootState& support = feet_[other];
      const Eigen::Vector2d hold = support.planted ? support.anchor : support.to;
      long j = support.planted ? k + 1
                               : std::max(k + 1, stepOfTime(support.liftTime + support.swingTime));
      while (j - k < swing && j <= steps_ && holdsAt(other, hold, j)) ++j;
      swing = std::clamp(j - k - kLandingLead, std::min(shortest, longest), swing);
    }
    if (forcedSwing > 0) swing = forcedSwing;
    Eigen::Vector2d keyTarget;
    if (!target && keyLanding(l, k, swing, keyTarget)) target = &keyTarget;
    foot.planted = false;
    foot.stepping = true;
    foot.pivot = -1;
    foot.rest.reset();
    foot.shift.reset();
    foot.liftTime = timeOfStep(k);
    foot.swingTime = static_cast<double>(swing) * h;
    foot.from = foot.anchor;
    Eigen::Vector2d hipThen;
    std::optional<double> riserEdge;  // a step up onto a high riser's tread: the edge's x
    foot.to = landingOf(l, k, swing, forwards, target, hipThen, riserEdge);
    double highest = std::max(foot.from.y(), foot.to.y());
    for (int i = 1; i < 8; ++i) {
      const double xi = foot.from.x() + (foot.to.x() - foot.from.x()) * i / 8.0;
      highest = std::max(highest, surface_->heightOr(xi, hipThen.y() - 0.05, highest - kFootGap) + kFootGap);
    }
    foot.clearance = kStepClearance + highest - std::max(foot.from.y(), foot.to.y());
    foot.overEdge = false;
    if (!target && settings_.highRiserSteps) liftOverEdge(l, hipThen, foot);
    if (riserEdge && settings_.riserHop && legs_.size() == 2 && feet_[other].planted) {
      swing = raiseOverRiser(l, k, swing, forwards, *riserEdge, foot);
      foot.swingTime = static_cast<double>(swing) * h;
    }
    foot.jointSwing = planJointSwing(l, k, swing);
    ++liftoffs_;
  }

  // A step up onto a high riser's tread with the other foot still on the lower surface (issue
  // 13): the puppet hops. A scholar's leg on the tread cannot pass the edge from a hip the foot
  // below still reaches (the thigh would pass its limit, the knee its stop: the foot was held
  // against the riser's face and jumped onto the tread at the landing), so the puppeteer lifts
  // the body as the foot goes up: over the last riserHopRamp before the foot comes over the
  // edge the pelvis rises smoothly by the least that lets the leg put the sole's middle
  // kStepClearance over the tread at every point of its way over the edge with the thigh and
  // the knee kLimitMargin inside their limits; it holds that height until the stance it
  // follows (liftOverHighRisers) has risen past it (at most kHopHold, then fading over
  // kHopFade), the corner smoothed over riserHopSettle; the foot behind is carried off and
  // hangs or steps after it. The swing is lengthened (to at most twice the pendulum's) until
  // the raised hip still reaches the landing. Where the body above the legs would touch an
  // obstacle it rises less (bisected). Returns the swing, internal steps.
  long raiseOverRiser(size_t l, long k, long swing, double forwards, double edge, const FootState& foot) {
    constexpr double kLimitMargin = 3 * M_PI / 180;  // rad
    constexpr double kHopHold = 0.6;                 // s
    constexpr double kHopFade = 0.3;                 // s
    constexpr double kMostRise = 0.15;               // m
    const double h = settings_.internalStep;
    const auto [rear, front] = footExtent(l);
    const double ahead = forwards > 0 ? front : -rear, behind = forwards > 0 ? -rear : front;
    const double tread = surface_->heightOr(edge + forwards * kEdgeClearance, foot.to.y() + 0.05, foot.to.y()) + kStepClearance;
    const Joint &thigh = thighOf(l), &shin = shinOf(l);
    // The least rise of the hip at step kk that puts the sole's middle on `at` inside the limits.
    auto riseFor = [&](long kk, const Eigen::Vector2d& at) {
      const Eigen::Vector2d hip = hipAt(kk, l);
      const double theta = baseAt(kk)[2];
      for (double dy = 0; dy <= kMostRise + 1e-9; dy += 0.002) {
        const LegReach r = reachPoint(hip + Eigen::Vector2d(0, dy), shin.pivot, soleMiddle(l), at);
        if (!r.reached) return dy;  // higher, it only reaches less
        const double t = r.thigh - theta, bend = std::remainder(r.shin - r.thigh, 2 * M_PI);
        if (t <= thigh.maxAngle - kLimitMargin && t >= thigh.minAngle + kLimitMargin &&
            bend >= shin.minAngle + kLimitMargin && bend <= shin.maxAngle - kLimitMargin)
          return dy;
      }
      return kMostRise;
    };
    // The rise a swing of `steps` needs, and the first step at which its foot is over the edge
    // (the foot's path as footPathPoint goes along it).
    auto needFor = [&](long steps, long& over) {
      double need = 0;
      over = k + steps;
      for (int i = 1; i <= kEdgeSamples; ++i) {
        const double u = static_cast<double>(i) / kEdgeSamples;
        const double along = minimumJerk(u);
        const double x = foot.from.x() + along * (foot.to.x() - foot.from.x());
        if (forwards * (x - edge) + ahead < 0 || forwards * (x - edge) - behind > kEdgeClearance) continue;
        const long kk = k + steps * i / kEdgeSamples;
        over = std::min(over, kk);
        need = std::max(need, riseFor(kk, {x, tread}));
      }
      return need;
    };
    const long longest = 2 * std::max(1L, static_cast<long>(std::lround(swingDuration(l) / h)));
    const double reach = holdReach(l) - kReachMargin;
    long over = k + swing;
    double need = needFor(swing, over);
    while (swing < longest && k + swing < steps_ && (foot.to - hipAt(k + swing, l) - Eigen::Vector2d(0, need)).norm() > reach) {
      swing += kHopLengthening;
      need = needFor(swing, over);
    }
    if (!(need > 1e-4) || over <= k) return swing;
    const long rampFrom = std::max(k, over - static_cast<long>(std::lround(settings_.riserHopRamp / h)));
    const long holdEnd = std::min(steps_ + 1, over + static_cast<long>(std::lround(kHopHold / h)));
    const long end = std::min(steps_ + 1, holdEnd + static_cast<long>(std::lround(kHopFade / h)));
    const double overY = baseAt(over)[1];  // the pelvis height where the foot comes over, before the rise
    // The rise at steps k + 1 .. end with `share` of the need: up to `over` a smoothstep from
    // rampFrom; after it, the held height over the stance, fading after holdEnd, smoothed.
    auto riseWith = [&](double share) {
      std::vector<double> rise;
      for (long kk = k + 1; kk <= end; ++kk) {
        if (kk <= over) {
          rise.push_back(share * need * smoothStep01(static_cast<double>(kk - rampFrom) / static_cast<double>(std::max(1L, over - rampFrom))));
          continue;
        }
        const double fade = 1 - smoothStep01(static_cast<double>(kk - holdEnd) / static_cast<double>(std::max(1L, end - holdEnd)));
        rise.push_back(fade * std::max(0.0, overY + share * need - baseAt(kk)[1]));
      }
      // After `over` the corner where the stance rises past the held height is rounded (a box
      // average, twice, over riserHopSettle either side; nothing is raised past `end`).
      const long r = std::max(1L, static_cast<long>(std::lround(settings_.riserHopSettle / h)));
      const long m = static_cast<long>(rise.size()), first = over - k;  // rise[first] is step over + 1
      for (int pass = 0; pass < 2 && first < m; ++pass) {
        std::vector<double> sum(rise.size() + 1, 0.0);
        for (long i = 0; i < m; ++i) sum[static_cast<size_t>(i + 1)] = sum[static_cast<size_t>(i)] + rise[static_cast<size_t>(i)];
        std::vector<double> smoothed = rise;
        for (long i = first; i < m; ++i) {
          const long a = std::max(first - 1, i - r), b = std::min(m - 1, i + r);
          const double past = static_cast<double>(std::max(0L, i + r - (m - 1)));  // zeros beyond the end
          smoothed[static_cast<size_t>(i)] = (sum[static_cast<size_t>(b + 1)] - sum[static_cast<size_t>(a)]) / (static_cast<double>(b - a + 1) + past);
        }
        rise = smoothed;
      }
      return rise;
    };
    auto bodyFreeWith = [&](double share) {
      const std::vector<double> rise = riseWith(share);
      for (long kk = k + 1; kk <= end; kk += kBodyCheckEvery) {
        Configuration q = baseAt(kk);
        q[1] += rise[static_cast<size_t>(kk - k - 1)];
        if (bodyWorld().touches(q)) return false;
      }
      return true;
    };
    const double share = bodyFreeWith(1.0) ? 1.0 : lastFreeShare(0.0, 1.0, kHopBisections, bodyFreeWith);
    const std::vector<double> rise = riseWith(share);
    for (long kk = k + 1; kk <= end; ++kk) {
      const double dy = rise[static_cast<size_t>(kk - k - 1)];
      base_[static_cast<size_t>(kk + 1)][1] += dy;
      raised_[static_cast<size_t>(kk + 1)] += dy;
    }
    return swing;
  }

  // A step over an edge (a riser, a rock's side: the surface along the way more than
  // kEdgeTolerance off the straight line from lift-off to landing): the path's lift is raised
  // until at each fortieth of the swing the whole foot, kEdgeClearance / 2 either side, passes
  // kSwingClearance over the surface under it (the lift is least near lift-off and landing,
  // where a foot lifting from the foot of a riser or landing just past its edge would otherwise
  // drag its toe or heel through the corner), at most kEdgeLift; and the swing is marked, so
  // that a swing through the joint angles is checked at as many poses.
  void liftOverEdge(size_t l, const Eigen::Vector2d& hipThen, FootState& foot) const {
    const double below = std::max(hipThen.y(), foot.from.y() + 0.1) - 0.05;
    auto surfaceAt = [&](double x) { return surface_->heightOr(x, below, foot.from.y() - kFootGap); };
    const auto [rear, front] = footExtent(l);
    if (!highRiserWithin(std::min(foot.from.x(), foot.to.x()) + rear, std::max(foot.from.x(), foot.to.x()) + front, surfaceAt))
      return;
    foot.overEdge = true;
    double lift = foot.clearance;
    for (int i = 1; i < kEdgeSamples; ++i) {
      const double u = static_cast<double>(i) / kEdgeSamples;
      const double along = minimumJerk(u);
      const double x = foot.from.x() + along * (foot.to.x() - foot.from.x());
      const double base = foot.from.y() + along * (foot.to.y() - foot.from.y());
      double top = -std::numeric_limits<double>::infinity();
      for (int j = 0; j <= 8; ++j)
        top = std::max(top, surfaceAt(x + rear - 0.5 * kEdgeClearance + (front - rear + kEdgeClearance) * j / 8.0));
      const double arch = u * (1 - u), rise = 64 * arch * arch * arch;
      lift = std::max(lift, (top + kFootGap + kSwingClearance - base) / rise);
    }
    foot.clearance = std::min(lift, kEdgeLift);
  }

  // A landing point (the sole's middle) moved back, towards where the foot comes from, until the
  // whole foot with kEdgeClearance either side lies over a surface without an edge (a riser, a
  // rock's side): a foot set down with its toe against a riser's face or its heel over a tread's
  // edge would have the stance drive the boot into the riser as the shin turns over it (the leg
  // then was pushed out of the obstacle, its planted foot dragged back 10 cm). At most
  // kEdgeRetreat back, and never behind where the hip will be (`hipThen`): a foot set down
  // behind the hip (the rock's side ahead, legs-20 moved a landing back beside the other foot)
  // is carried out of reach at once, and the step after it, forced short, jolts the leg up onto
  // the rock; the point unchanged where no position within that is clear (the foot then lands
  // on the rock's slope).
  template <typename SurfaceAt>
  Eigen::Vector2d clearOfEdges(size_t l, const Eigen::Vector2d& to, double forwards, const Eigen::Vector2d& hipThen,
                               const SurfaceAt& surfaceAt) const {
    const auto [rear, front] = footExtent(l);
    for (double back = 0; back <= kEdgeRetreat + 1e-9; back += 0.002) {
      const double x = to.x() - forwards * back;
      if (forwards * (x - hipThen.x()) < 0) break;
      if (evenUnderFoot(l, x, surfaceAt) || lowRiserWithin(x + rear - kEdgeClearance, x + front + kEdgeClearance, surfaceAt))
        return {x, back > 0 ? surfaceAt(x) : to.y()};
    }
    return to;
  }

  // Whether a riser's edge (a rise or drop of the surface by more than kEdgeTolerance within
  // 2 mm) lies between x = a and b (a < b) that is high against this puppet's legs
  // (isHighRiser: the terrain's step is, a stair's is not); lowRiserWithin: one that is not.
  template <typename SurfaceAt>
  bool riserWithin(double a, double b, bool high, const SurfaceAt& surfaceAt) const {
    for (double x = a; x < b; x += kEdgeProbe) {
      const double step = std::fabs(surfaceAt(x + kEdgeProbe) - surfaceAt(x));
      if (step > kEdgeTolerance && isHighRiser(puppet_, std::fabs(riseAcrossEdge(x, 1, surfaceAt))) == high) return true;
    }
    return false;
  }
  // How far the surface rises across an edge found between x and x + dir * kEdgeProbe (dir +1
  // or -1): from a probe behind it to two ahead, so that the whole riser counts.
  template <typename SurfaceAt>
  static double riseAcrossEdge(double x, double dir, const SurfaceAt& surfaceAt) {
    return surfaceAt(x + dir * (2 * kEdgeProbe)) - surfaceAt(x - dir * kEdgeProbe);
  }
  template <typename SurfaceAt>
  bool highRiserWithin(double a, double b, const SurfaceAt& surfaceAt) const { return riserWithin(a, b, true, surfaceAt); }
  template <typename SurfaceAt>
  bool lowRiserWithin(double a, double b, const SurfaceAt& surfaceAt) const { return riserWithin(a, b, false, surfaceAt); }

  // The foot's extent behind and ahead of its sole's middle along x (shin frame; rear <= 0 <= front).
  std::pair<double, double> footExtent(size_t l) const {
    double rear = 0, front = 0;
    for (const Eigen::Vector2d& p : footPoints_[l]) {
      rear = std::min(rear, p.x() - soleMiddle(l).x());
      front = std::max(front, p.x() - soleMiddle(l).x());
    }
    return {rear, front};
  }

  // A step up a riser: where a rise of the surface (an edge up, more than kEdgeTolerance within
  // 2 mm) lies between the hip and the front of the foot at its landing point `to` (with
  // kEdgeClearance), the foot goes up onto the tread instead of being set down against the
  // riser's foot: its heel kEdgeClearance past the edge, and farther on where the leg would fold
  // its knee within kFoldMargin of its stop (the hip, held down to the lower foot's reach, is
  // little higher over the tread than the leg is long folded), the first such point whose
  // surface is even under the foot and which the leg reaches from where the hip will be. A
  // puppeteer puts the front foot well up on a high step and lifts the body over it.
  // Nothing when there is no rise ahead or no such point within kEdgeRetreat; else `edgeAt` is
  // set to the edge's x.
  template <typename SurfaceAt>
  std::optional<Eigen::Vector2d> overRiser(size_t l, const Eigen::Vector2d& hipThen, const Eigen::Vector2d& to,
                                           double forwards, double reach, const SurfaceAt& surfaceAt,
                                           std::optional<double>& edgeAt) const {
    const auto [rear, front] = footExtent(l);
    const double ahead = forwards > 0 ? front : -rear, behind = forwards > 0 ? -rear : front;  // along the step
    const double end = forwards * (to.x() - hipThen.x()) + ahead + kEdgeClearance;
    std::optional<double> edge;
    for (double d = 0; d <= end; d += kEdgeProbe) {
      const double x = hipThen.x() + forwards * d;
      if (surfaceAt(x + forwards * kEdgeProbe) - surfaceAt(x) > kEdgeTolerance &&
          isHighRiser(puppet_, riseAcrossEdge(x, forwards, surfaceAt))) {
        edge = d + kEdgeProbe;
        break;
      }
    }
    if (!edge) return std::nullopt;
    // (Only the landing is chosen here; from a hip held low for the lower foot the leg cannot
    // pass the edge inside its limits on the way there: the step becomes a hop, raiseOverRiser.)
    const double fold = foldReach(l) + kRiserFoldSpare;
    for (double d = *edge + behind + kEdgeClearance; d <= *edge + behind + kEdgeClearance + kEdgeRetreat; d += 0.002) {
      const double x = hipThen.x() + forwards * d;
      const Eigen::Vector2d at{x, surfaceAt(x)};
      const double distance = (at - hipThen).norm();
      if (distance > reach) break;
      if (distance < fold || !evenUnderFoot(l, x, surfaceAt)) continue;
      edgeAt = hipThen.x() + forwards * *edge;
      return at;
    }
    return std::nullopt;
  }

  // Whether the surface under leg l's foot with its sole's middle at x, with kEdgeClearance
  // either side, lies on a straight line (within kEdgeTolerance).
  template <typename SurfaceAt>
  bool evenUnderFoot(size_t l, double x, const SurfaceAt& surfaceAt) const {
    const auto [rear, front] = footExtent(l);
    const double a = x + rear - kEdgeClearance, b = x + front + kEdgeClearance;
    const double ya = surfaceAt(a), yb = surfaceAt(b);
    for (int i = 1; i < 8; ++i) {
      const double xi = a + (b - a) * i / 8.0;
      if (std::fabs(ya + (yb - ya) * i / 8.0 - surfaceAt(xi)) >= kEdgeTolerance) return false;
    }
    return true;
  }

  // Where a foot stepping along its path has its sole's middle at phase u: minimum jerk along
  // the way and a lift of the same smoothness, so that the foot leaves and meets the surface with
  // no speed and no acceleration (a cosine's is largest just there, where the leg is near its
  // full reach and its angles follow the foot fastest).
  Eigen::Vector2d footPathPoint(const FootState& foot, double u) const {
    const double along = minimumJerk(u);
    const double x = foot.from.x() + along * (foot.to.x() - foot.from.x());
    const double base = foot.from.y() + along * (foot.to.y() - foot.from.y());
    const double ground = surface_->heightOr(x, std::max(base, foot.to.y()) + 0.2, base) + kFootGap;
    const double arch = u * (1 - u);
    const double rise = 64 * arch * arch * arch;  // 1 at mid-swing
    return {x, std::max(base + foot.clearance * rise, ground)};
  }

  // The largest angular acceleration of leg l's thigh or knee (relative angles, rad/s^2) over
  // a swing along the foot's path from step k over `swing` steps (sampled as JointSwing's).
  double footPathPeak(size_t l, long k, long swing) const {
    constexpr int kSamples = 40;
    const FootState& foot = feet_[l];
    std::vector<std::pair<double, double>> angles;
    LegState pose = history_[l][static_cast<size_t>(k)];
    for (int i = 0; i <= kSamples; ++i) {
      const long kk = k + swing * i / kSamples;
      const Eigen::Vector2d at = footPathPoint(foot, static_cast<double>(kk - k) / static_cast<double>(swing));
      LegState next = pose;
      legOnto(l, kk, at.x(), at.y(), pose, next);
      pose = next;
      angles.push_back(relativeAngles(pose, baseAt(kk)[2]));
    }
    const double dt = static_cast<double>(swing) * settings_.internalStep / kSamples;
    double peak = 0;
    for (size_t i = 1; i + 1 < angles.size(); ++i)
      peak = std::max({peak, std::fabs(angles[i - 1].first - 2 * angles[i].first + angles[i + 1].first) / (dt * dt),
                       std::fabs(angles[i - 1].second - 2 * angles[i].second + angles[i + 1].second) / (dt * dt)});
    return peak;
  }

  // A leg's relative (thigh, shin) angles in state a at step ka, and their rates from there to state b at step kb, rad/s.
  std::pair<std::pair<double, double>, std::pair<double, double>> anglesAndRates(const LegState& a, long ka,
                                                                                const LegState& b, long kb) const {
    const auto ra = relativeAngles(a, baseAt(ka)[2]), rb = relativeAngles(b, baseAt(kb)[2]);
    const double dt = static_cast<double>(kb - ka) * settings_.internalStep;
    return {ra, {(rb.first - ra.first) / dt, (rb.second - ra.second) / dt}};
  }

  // Plans leg l's swing lifting at step k and landing `swing` steps later at foot.to through the
  // leg's joint angles (JointSwing): from the lift-off angles moving as the stance moved them to
  // the landing pose moving as the stance will, with the lift and fold (swingFolds) of the
  // least peak angular acceleration that keeps every foot point over the surface (by 5 mm at
  // mid-swing, 1 mm near the ends) and the leg clear of the obstacles and inside its joint
  // limits at every tenth of the swing. False when none of them swings more smoothly than the
  // foot's own path would, or the swing crosses a turn or the film's ends: the foot then
  // follows its path (footPathPoint).
  bool planJointSwing(size_t l, long k, long swing) {
    FootState& foot = feet_[l];
    const long land = k + swing;
    if (k - kRateSpan < 0 || land + kRateSpan > steps_ || segmentAt(segments_, timeOfStep(land + kRateSpan)) != segment_)
      return false;
    JointSwing js;
    js.duration = static_cast<double>(swing) * settings_.internalStep;
    if (js.duration < kShortestJointSwing * swingDuration(l)) return false;
    const auto liftRates = anglesAndRates(history_[l][static_cast<size_t>(k - kRateSpan)], k - kRateSpan,
                                          history_[l][static_cast<size_t>(k)], k).second;
    const LegState& lifting = history_[l][static_cast<size_t>(k)];
    LegState landing = lifting, after = lifting;
    if (!legOnto(l, land, foot.to.x(), foot.to.y(), lifting, landing, true) ||
        !legOnto(l, land + kRateSpan, foot.to.x(), foot.to.y(), landing, after, true))
      return false;
    const auto [landAngles, landRates] = anglesAndRates(landing, land, after, land + kRateSpan);
    const auto liftNow = relativeAngles(lifting, baseAt(k)[2]);
    js.thigh0 = liftNow.first, js.shin0 = liftNow.second;
    js.thighRate0 = liftRates.first, js.shinRate0 = liftRates.second;
    js.thigh1 = landAngles.first, js.shin1 = landAngles.second;
    js.thighRate1 = landRates.first, js.shinRate1 = landRates.second;
    const Joint &thigh = thighOf(l), &shin = shinOf(l);
    const LegCollisionChecker& checker = *checkers_[segment_][l];
    // The folds by the swing's peak angular acceleration with each, least first.
    std::vector<std::pair<double, std::pair<double, double>>> byPeak;
    for (const auto& fold : swingFolds()) {
      js.thighLift = fold.first, js.kneeFold = fold.second;
      byPeak.push_back({js.peakAcceleration(), fold});
    }
    std::stable_sort(byPeak.begin(), byPeak.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const double pathPeak = footPathPeak(l, k, swing);
    for (const auto& [peak, fold] : byPeak) {
      if (peak >= pathPeak) break;  // the foot's path swings more smoothly
      js.thighLift = fold.first, js.kneeFold = fold.second;
      bool clear = true;
      const int samples = foot.overEdge ? kEdgeSamples : kSwingSamples;
      for (int i = 1; i < samples && clear; ++i) {
        const long kk = k + swing * i / samples;
        const double u = static_cast<double>(kk - k) / static_cast<double>(swing);
        const auto [t, sh] = js.at(u);
        if (t < thigh.minAngle || t > thigh.maxAngle || sh < shin.minAngle || sh > shin.maxAngle) {
          clear = false;
          break;
        }
        const LegState pose = legAt(baseAt(kk)[2], 0, t, sh);
        double low = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& p : footPoints_[l]) low = std::min(low, heightAbove(shinPointWorld(l, kk, pose, p)));
        Configuration q = baseAt(kk);
        writeLeg(q, legs_[l], t, sh);
        const double lift = JointSwing::bump(u);
        clear = low >= 0.5 * kFootGap + kSwingClearance * lift * lift && checker.isFree(q);
      }
      if (!clear) continue;
      foot.swing = js;
      return true;
    }
    return false;
  }

  // One internal step of one leg with its foot. A planted foot holds its anchor (static
  // friction) while the leg's push stays inside the friction cone, scaled by the share of the
  // weight the foot carries (lever rule between the planted feet): once the other foot has taken
  // the weight, or the body carries the leg to the edge of its reach, it lifts and steps,
  // swinging through (at most a pendulum's half period) to land ahead of where the hip will be,
  // while the other foot holds. The anchor is never moved: a foot the body carries off steps
  // after it, one the body lifts off hangs as a pendulum again.
  LegState advanceLeg(size_t l, long k) {
    const double h = settings_.internalStep;
    FootState& foot = feet_[l];
    const LegState& now = history_[l][static_cast<size_t>(k)];
    const double t = timeOfStep(k + 1);
    const double landing = std::max(h, puppet_.contact.landing);
    advanceShift(foot, t);
    if (foot.settling) {  // a free leg that came down: the offset to the planted pose fades out
      LegState next = now;
      plantedLeg(l, k + 1, foot, now, next);
      if (foot.settle.applyTo(next, t, landing)) {
        foot.settling = false;
        foot.planted = true;
        ++footfalls_;
      }
      return withVelocity(l, k, now, next);
    }
    if (!foot.planted && !foot.stepping) {  // a free leg: the paper's pendulum
      LegState next = stepLeg(l, k);
      if (!settings_.footContact || surface_->empty()) return next;
      const Eigen::Vector2d heel = cornerWorld(l, k + 1, next, false), toe = cornerWorld(l, k + 1, next, true);
      if (std::min(heightAbove(heel), heightAbove(toe)) > kFootGap) return next;
      // It comes down on the surface and will hold where it touched; the leg settles onto the
      // planted pose over the puppet's landing time instead of snapping onto it.
      const Eigen::Vector2d middle = soleMiddleWorld(l, k + 1, next);
      foot.anchor = {middle.x(), surface_->heightOr(middle.x(), middle.y() + 0.05, middle.y()) + kFootGap};
      LegState planted = next;
      plantedLeg(l, k + 1, foot, next, planted);
      foot.settling = true;
      foot.settle = AngleFade::between(t, next, planted);
      return next;
    }
    LegState next = now;
    if (foot.stepping) {
      const double u = std::clamp((t - foot.liftTime) / foot.swingTime, 0.0, 1.0);
      if (foot.jointSwing) {
        const auto [thigh, shin] = foot.swing.at(u);
        const double theta = baseAt(k + 1)[2];
        next.thigh.angle = near(theta + thigh, now.thigh.angle);
        next.shin.angle = near(theta + thigh + shin, now.shin.angle);
        if (u >= 1) {
          foot.stepping = false;
          foot.jointSwing = false;
          foot.planted = true;
          foot.anchor = foot.to;
          ++footfalls_;
        }
        return withVelocity(l, k, now, next);
      }
      const Eigen::Vector2d at = footPathPoint(foot, u);
      const double x = at.x(), y = at.y();
      legOnto(l, k + 1, x, y, now, next);
      if (u >= 1) {
        foot.stepping = false;
        foot.planted = true;
        foot.anchor = {x, y};
        ++footfalls_;
        // Held, the foot rests on the surface itself (holdFoot): a toe-down sole over a falling
        // slope comes down below the level its path ended at (up to kSettleDepth). The leg settles
        // onto that rest over the puppet's landing time instead of jumping onto it.
        LegState resting = next;
        plantedLeg(l, k + 1, foot, next, resting, true);
        foot.rest = AngleFade::between(t, next, resting);
      }
      return withVelocity(l, k, now, next);
    }
    holdFoot(l, k + 1, foot, now, next);
    if (foot.shift && foot.shift->rising) easeTowardsTurn(l, k, foot, now, next);
    // A foot come down by its path over a falling slope: the offset to its rest fades out.
    if (foot.rest && foot.rest->applyTo(next, t, landing)) foot.rest.reset();
    const size_t other = 1 - l;
    if (keyStep(l, k)) return withVelocity(l, k, now, next);
    const bool otherHolds = legs_.size() == 2 && feet_[other].planted;
    const Eigen::Vector2d hip = hipAt(k + 1, l);
    const double travel = baseAt(k + 2)[0] - baseAt(k + 1)[0];
    const bool moving = std::fabs(travel) > 0.02 * h;
    const double forwards = moving ? (travel > 0 ? 1 : -1) : (hip.x() >= foot.anchor.x() ? 1 : -1);
    const double leanTangent = forwards * (hip.x() - foot.anchor.x()) / std::max(1e-6, hip.y() - foot.anchor.y());
    double share = 1;
    if (otherHolds) {
      const double span = forwards * (feet_[other].anchor.x() - foot.anchor.x());
      if (span > 1e-6) share = std::clamp(forwards * (feet_[other].anchor.x() - hip.x()) / span, 0.0, 1.0);
    }
    // At the next step the leg would have to stretch past its reach, or fold its knee past
    // its stop: let go now.
    const bool leaving = !holds(l, k + 2) || (otherHolds && tooFolded(l, k + 2));
    if (otherHolds && ((moving && leanTangent > puppet_.contact.friction * share) || leaving)) {
      startStep(l, k, forwards);
    } else if (!otherHolds && leaving) {
      if (hip.y() - foot.anchor.y() > holdReach(l) + kStepClearance) {
        foot.planted = false;  // lifted well clear of the surface (a climb, a leap): a free pendulum again
        foot.pivot = -1;
        foot.shift.reset();
        ++liftoffs_;
      } else {
        startStep(l, k, forwards);  // the only support, carried off or lifted a little: it steps after the body
      }
    }
    return withVelocity(l, k, now, next);
  }

  // The leg's angles clamped into the joint limits, with the step's velocities.
  LegState withVelocity(size_t l, long k, const LegState& now, LegState next) const {
    const double h = settings_.internalStep;
    const double theta = baseAt(k + 1)[2];
    next.thigh.angle = theta + clampToLimits(thighOf(l), next.thigh.angle - theta);
    next.shin.angle = next.thigh.angle + clampToLimits(shinOf(l), next.shin.angle - next.thigh.angle);
    next.thigh.velocity = (next.thigh.angle - now.thigh.angle) / h;
    next.shin.velocity = (next.shin.angle - now.shin.angle) / h;
    return next;
  }

  // A soft joint limit: over the last `softZone` of the range a critically damped spring
  // pushes the segment back (relative to its parent at `base`, moving at `baseVelocity`).
  void softLimit(PendulumState& s, double base, double baseVelocity, const Joint& joint) const {
    // The zone never reaches past half way to the hanging pose (0), so a leg at rest feels none.
    applySoftLimit(s, base, baseVelocity, joint.minAngle, joint.maxAngle, 0.0, settings_.softZone,
                   settings_.softStiffness, settings_.internalStep);
  }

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
    softLimit(next.thigh, qp[2], (qp[2] - q0[2]) / h, thighJoint);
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
    softLimit(next.shin, next.thigh.angle, next.thigh.velocity, shinJoint);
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
      const LegCollisionChecker& checker = *checkers_[segment_][l];
      if (!checker.isFree(q)) {
        correctedAt_[static_cast<size_t>(k)] = 1;
        // The leg swinging into an obstacle from a free pose stops where it touches (an inelastic
        // contact); only a leg the body carried in is searched out.
        if (auto pose = freeLegPose(checker, q, previousTick_[l], settings_, memory_[l], tally_)) {
          thigh = pose->first, shin = pose->second;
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
  std::vector<FacingSegment> segments_;
  std::vector<std::unique_ptr<GroundSurface>> surfaces_;                   // per segment
  std::vector<std::vector<std::unique_ptr<LegCollisionChecker>>> checkers_;  // per segment, per leg
  std::vector<std::unique_ptr<CollisionWorld>> bodies_;                     // per segment: the body above the legs (built when a hop first needs it)
  size_t segment_ = 0;                     // the segment of the step being simulated
  const GroundSurface* surface_ = nullptr;  // its surface
  long steps_ = 0;
  std::vector<Configuration> base_;               // sampled trajectory at steps -1 .. steps + 1 (raised where raiseOverRiser lifts the body)
  std::vector<double> raised_;                    // per base_ entry: how far raiseOverRiser raised the pelvis there, m
  std::vector<int> keyStepped_;                   // per key frame: the legs that stepped to its pose (bit l)
  std::vector<std::vector<LegState>> history_;    // per leg, per step
  std::vector<char> correctedAt_, unresolvedAt_;  // per step
  std::vector<int> plantedAt_;                    // per step: bit l set while leg l's foot is planted
  std::vector<std::pair<double, double>> previousTick_;
  std::vector<LegSearchMemory> memory_;  // per leg: what its last search at a tick proved
  SearchTally tally_;
  std::vector<KeyFrame> keys_;
  std::vector<Sole> soles_;
  std::vector<std::vector<Eigen::Vector2d>> footPoints_;  // per leg: the shin outline's points near its sole (shin frame)
  std::vector<FootState> feet_;
  long footfalls_ = 0, liftoffs_ = 0;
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

// Where key frames name leg angles, the legs reach them at the key frame's time: the difference
// to the simulated angle there is added, fading smoothly to nothing `blend` seconds either side.
void honourKeyLegAngles(const std::vector<KeyFrame>& keys, const LegSimulation& sim, double blend, double t,
                        Configuration& q) {
  for (const KeyFrame& key : keys) {
    const double u = std::fabs(t - key.time) / blend;
    if (u >= 1) continue;
    const double w = 1 - u * u * (3 - 2 * u);
    Configuration simulated;
    bool computed = false;
    for (int joint = 7; joint <= 10; ++joint) {
      const int d = configIndexOfJoint(joint);
      const auto& angle = key.q[static_cast<size_t>(d)];
      if (!angle) continue;
      if (!computed) simulated = sim.legsAt(key.time), computed = true;
      q[d] += w * (*angle - simulated[d]);
    }
  }
}

// The value of entry d at time t, interpolated linearly between the frames around it (the
// first or last frame's outside them).
double valueAt(const std::vector<TimedConfiguration>& frames, int d, double t) {
  if (t <= frames.front().t) return frames.front().q[d];
  if (t >= frames.back().t) return frames.back().q[d];
  auto it = std::upper_bound(frames.begin(), frames.end(), t,
                             [](double time, const TimedConfiguration& f) { return time < f.t; });
  const TimedConfiguration &b = *it, &a = *(it - 1);
  const double f = (t - a.t) / (b.t - a.t);
  return a.q[d] + f * (b.q[d] - a.q[d]);
}

// Whether a key frame at time t names the leg's thigh or shin angle (the leg keeps it there).
bool keyNamesLeg(const std::vector<KeyFrame>& keys, double t, const Leg& leg) {
  for (const KeyFrame& key : keys)
    if (std::fabs(key.time - t) < 1e-9 &&
        (key.q[static_cast<size_t>(configIndexOfJoint(leg.thigh))] || key.q[static_cast<size_t>(configIndexOfJoint(leg.shin))]))
      return true;
  return false;
}

// Smooths the angles of each leg over the frames where its foot is lifted (a planted leg is
// left exactly as the contact holds it; key frames naming leg angles keep them): `passes` of
// the binomial filter [1 4 6 4 1] / 16 with taps `tap` seconds apart over the thigh and shin
// angles, a frame taking the smoothed angles only where its leg stays free of the obstacles.
// The pendulum and the corrections give the shape of the swing; this takes out the
// frame-to-frame kinks where a swing starts, lands or is bent out of an obstacle. The taps are
// times, not frames, so that films at different frame rates agree. Returns the leg-frames changed.
long smoothLiftedLegs(const std::vector<Leg>& legs, const LegSimulation& sim, const std::vector<KeyFrame>& keys,
                      const std::vector<int>& plantedFeet, int passes, double tap,
                      std::vector<TimedConfiguration>& frames) {
  const size_t n = frames.size();
  if (n < 3 || passes <= 0 || !(tap > 0)) return 0;
  std::vector<std::vector<char>> changed(legs.size(), std::vector<char>(n, 0));
  for (size_t l = 0; l < legs.size(); ++l) {
    const int ti = configIndexOfJoint(legs[l].thigh), si = configIndexOfJoint(legs[l].shin);
    for (int pass = 0; pass < passes; ++pass) {
      const std::vector<TimedConfiguration> before = frames;
      for (size_t i = 0; i < n; ++i) {
        const double t = before[i].t;
        if (t - 2 * tap < before.front().t - 1e-9 || t + 2 * tap > before.back().t + 1e-9) continue;
        if (plantedFeet[i] & (1 << l)) continue;
        if (keyNamesLeg(keys, t, legs[l])) continue;
        auto smooth = [&](int d) {
          return (valueAt(before, d, t - 2 * tap) + 4 * valueAt(before, d, t - tap) + 6 * before[i].q[d] +
                  4 * valueAt(before, d, t + tap) + valueAt(before, d, t + 2 * tap)) / 16;
        };
        Configuration q = frames[i].q;
        q[ti] = smooth(ti);
        q[si] = smooth(si);
        if (!sim.checker(l, t).isFree(q)) continue;
        frames[i].q[ti] = q[ti];
        frames[i].q[si] = q[si];
        changed[l][i] = 1;
      }
    }
  }
  long count = 0;
  for (const auto& leg : changed)
    for (char c : leg) count += c;
  return count;
}

// Fairs the lifted legs' frames between their planted ones (fairSwings): a leg's frames keep
// its angles where a key frame names them, and every faired pose stays inside the joints'
// limits and free of the obstacles of its frame's facing. Returns the leg-frames changed.
long fairLegs(const Puppet& puppet, const std::vector<Leg>& legs, const LegSimulation& sim, const std::vector<KeyFrame>& keys,
              const std::vector<int>& plantedFeet, const SwingFairingSettings& settings,
              std::vector<TimedConfiguration>& frames) {
  std::vector<FairedLeg> faired;
  for (const Leg& leg : legs) faired.push_back({configIndexOfJoint(leg.thigh), configIndexOfJoint(leg.shin)});
  std::vector<int> keep(frames.size(), 0);
  for (size_t i = 0; i < frames.size(); ++i)
    for (size_t l = 0; l < legs.size(); ++l)
      if (keyNamesLeg(keys, frames[i].t, legs[l])) keep[i] |= 1 << l;
  auto inside = [&](int joint, double angle) {
    const Joint& j = puppet.joint(joint);
    return angle >= j.minAngle - 1e-12 && angle <= j.maxAngle + 1e-12;
  };
  const Kinematics kinematics(puppet);
  // The planted leg at frame i put back onto its hold from `q`: the sole point it rests on keeps
  // its x (static friction) and the foot may only rise; of those poses the one nearest q's angles.
  auto release = [&](size_t l, size_t i, Configuration& q) {
    const size_t part = static_cast<size_t>(legs[l].shin - 1);
    const int ti = faired[l].thighIndex, si = faired[l].shinIndex;
    const Polygon stance = kinematics.worldOutlines(frames[i].q)[part];
    size_t v = 0;
    for (size_t j = 1; j < stance.size(); ++j)
      if (stance[j].y() < stance[v].y()) v = j;
    const Eigen::Vector2d held = stance[v];
    const double t0 = frames[i].q[ti], s0 = frames[i].q[si], wantT = q[ti], wantS = q[si];
    auto pointAt = [&](double t, double sh) {
      Configuration c = frames[i].q;
      c[ti] = t, c[si] = sh;
      return kinematics.worldOutlines(c)[part][v];
    };
    double bestT = t0, bestS = s0, best = (t0 - wantT) * (t0 - wantT) + (s0 - wantS) * (s0 - wantS);
    for (int step = 1; step <= 12; ++step) {  // thigh angles from the hold's towards q's and a little past
      const double t = t0 + step / 10.0 * (wantT - t0);
      // The shin angle that keeps the held point's x (secant steps from the hold's).
      double a = s0, fa = pointAt(t, a).x() - held.x(), b = s0 + 0.01, fb = pointAt(t, b).x() - held.x();
      for (int it = 0; it < 8 && std::fabs(fb) > 1e-6 && fb != fa; ++it) {
        const double c = b - fb * (b - a) / (fb - fa);
        a = b, fa = fb, b = c, fb = pointAt(t, b).x() - held.x();
      }
      if (std::fabs(fb) > 1e-5 || pointAt(t, b).y() < held.y() - 1e-5) continue;
      const double d = (t - wantT) * (t - wantT) + (b - wantS) * (b - wantS);
      if (d < best) best = d, bestT = t, bestS = b;
    }
    if (bestT == t0 && bestS == s0) return false;
    q[ti] = bestT, q[si] = bestS;
    return inside(legs[l].thigh, bestT) && inside(legs[l].shin, bestS);
  };
  return fairSwings(faired, plantedFeet, keep, settings,
                    [&](size_t l, size_t i, const Configuration& q) {
                      return inside(legs[l].thigh, q[faired[l].thighIndex]) &&
                             inside(legs[l].shin, q[faired[l].shinIndex]) && sim.checker(l, frames[i].t).isFree(q);
                    },
                    frames, release);
}

// The key frames, the first one's leg angles dropped where every one it gives is its joint's
// rest angle: the parser fills a first key frame's missing joints with the rest angles, and a
// leg it never named is the contact model's to place (a straight leg standing at full stretch
// could not hold its foot a moment).
std::vector<KeyFrame> withoutRestLegs(const Puppet& puppet, std::vector<KeyFrame> keys) {
  if (keys.empty()) return keys;
  auto& q = keys.front().q;
  for (int joint = 7; joint <= 10; ++joint) {
    const auto& angle = q[static_cast<size_t>(configIndexOfJoint(joint))];
    if (angle && std::fabs(*angle - puppet.joint(joint).rest) > 1e-12) return keys;
  }
  for (int joint = 7; joint <= 10; ++joint) q[static_cast<size_t>(configIndexOfJoint(joint))].reset();
  return keys;
}

}  // namespace

StatusOr<LegMotion> computeLegMotion(const Puppet& puppet, const NamedPolygons& obstacles,
                                     const std::vector<TimedConfiguration>& input,
                                     const LegMotionSettings& settings, const std::vector<KeyFrame>& namedKeys,
                                     const std::vector<int>& facings) {
  auto legs = legsOfPuppet(puppet);
  if (!legs.isOk()) return legs.status();
  SP_RETURN_IF_ERROR(checkInputs(puppet, *legs, input, settings));
  if (!facings.empty() && facings.size() != input.size())
    return Status::internal("legs: a facing per frame is needed");

  const std::vector<KeyFrame> keys = withoutRestLegs(puppet, namedKeys);
  LegMotion motion;
  LegMotionStats& stats = motion.stats;
  // Into the puppet's own frame, segment by segment; grounded there against each one's obstacles.
  const std::vector<FacingSegment> segments = facingSegments(input, facings, obstacles);
  std::vector<TimedConfiguration> trajectory, planned;
  std::vector<size_t> segmentOf;
  for (size_t s = 0; s < segments.size(); ++s) {
    std::vector<TimedConfiguration> part;
    for (const TimedConfiguration& f : input)
      if (segmentAt(segments, f.t) == s) part.push_back({f.t, f.q}), part.back().q[0] = segments[s].own(f.q[0]);
    planned.insert(planned.end(), part.begin(), part.end());
    segmentOf.insert(segmentOf.end(), part.size(), s);
    if (settings.footContact) {
      GroundStanceStats partStats;
      part = groundTrajectory(puppet, segments[s].obstacles, part, keys, settings.stance, &partStats);
      stats.stance.framesGrounded += partStats.framesGrounded;
      stats.stance.framesHeldByBody += partStats.framesHeldByBody;
      stats.stance.framesTilted += partStats.framesTilted;
    }
    trajectory.insert(trajectory.end(), part.begin(), part.end());
  }
  if (settings.footContact && segments.size() > 1) {  // the stance continuous through each turn
    std::vector<NamedPolygons> segmentObstacles;
    for (const FacingSegment& seg : segments) segmentObstacles.push_back(seg.obstacles);
    easeStanceAcrossTurns(puppet, segmentObstacles, segmentOf, planned, keys, settings.turnEase, trajectory);
  }
  LegSimulation sim(puppet, *legs, segments, trajectory, settings, keys);
  if (!sim.run()) return Status::interrupted("legs: interrupted");
  for (TimedConfiguration& f : trajectory) f.q[1] += sim.raisedAt(f.t);  // the hops up high risers

  stats.frames = static_cast<long>(trajectory.size());
  stats.footfalls = sim.footfalls();
  stats.liftoffs = sim.liftoffs();
  long lastStep = -1;  // ticks up to here belong to earlier frames
  std::vector<std::pair<double, double>> previous;
  std::vector<LegSearchMemory> memory(legs->size());  // per leg: what its last search at a frame proved
  for (size_t i = 0; i < trajectory.size(); ++i) {
    if (settings.stop && settings.stop()) return Status::interrupted("legs: interrupted");
    const TimedConfiguration& in = trajectory[i];
    Configuration q = sim.legsAtTime(in.t, in.q);
    honourKeyLegAngles(keys, sim, settings.keyBlend, in.t, q);
    const long step = sim.stepAtTime(in.t);
    stats.plantedFeet.push_back(sim.plantedAt(step));
    bool corrected = false, unresolved = false;
    for (long k = lastStep + 1; k <= step; ++k) corrected |= sim.correctedAt(k), unresolved |= sim.unresolvedAt(k);
    lastStep = std::max(lastStep, step);

    for (size_t l = 0; l < legs->size(); ++l) {
      const Leg& leg = (*legs)[l];
      const int ti = configIndexOfJoint(leg.thigh), si = configIndexOfJoint(leg.shin);
      if (previous.size() <= l) previous.push_back({q[ti], q[si]});
      if (!sim.checker(l, in.t).isFree(q)) {  // between two ticks the interpolated pose may touch
        // Stopped where it touches on its way from the last frame's free pose, else searched out.
        corrected = true;
        if (auto pose = freeLegPose(sim.checker(l, in.t), q, previous[l], settings, memory[l], sim.tally())) {
          writeLeg(q, leg, pose->first, pose->second);
        } else {
          unresolved = true;
          writeLeg(q, leg, in.q[ti], in.q[si]);
        }
      }
      previous[l] = {q[ti], q[si]};
    }
    bool contact = false;
    for (size_t l = 0; l < legs->size(); ++l) contact |= !sim.checker(l, in.t).isFree(q);
    if (corrected) ++stats.framesCorrected;
    if (unresolved) stats.framesWithoutFreePose.push_back(static_cast<long>(i));
    if (contact) ++stats.framesWithLegContact;
    motion.frames.push_back({in.t, q});
  }
  stats.framesSmoothed =
      smoothLiftedLegs(*legs, sim, keys, stats.plantedFeet, settings.swingSmoothing, settings.swingSmoothingTap,
                       motion.frames);
  stats.framesSmoothed += fairLegs(puppet, *legs, sim, keys, stats.plantedFeet, settings.fairing, motion.frames);
  for (size_t i = 0; i < motion.frames.size(); ++i)
    motion.frames[i].q[0] = input[i].q[0];  // back to the scene's x (the legs never move it; exact, as planned)
  const SearchTally& tally = sim.tally();
  stats.searches = tally.searches;
  stats.searchesFound = tally.found;
  stats.collisionChecks = tally.checks;
  stats.posesProven = tally.proven;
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
          {"poses_proven", s.posesProven},
          {"frames_without_free_pose", s.framesWithoutFreePose},
          {"frames_with_leg_contact", s.framesWithLegContact},
          {"frames_smoothed", s.framesSmoothed},
          {"planted_feet", s.plantedFeet},
          {"footfalls", s.footfalls},
          {"liftoffs", s.liftoffs},
          {"frames_grounded", s.stance.framesGrounded},
          {"frames_held_by_body", s.stance.framesHeldByBody},
          {"frames_tilted", s.stance.framesTilted}};
}

nlohmann::json walkMetricsJson(const WalkMetrics& m) {
  return {{"frames", m.frames},
          {"moving_frames", m.movingFrames},
          {"lower_foot_on_surface", m.lowerFootOnSurface},
          {"lower_foot_clearance_p95", m.lowerFootClearanceP95},
          {"planted_slip_p95", m.plantedSlipP95},
          {"near_surface_slip_p95", m.nearSurfaceSlipP95},
          {"thigh_correlation", m.thighCorrelation},
          {"near_thigh_range", m.nearThighRange},
          {"leg_second_difference_p99", m.legSecondDifferenceP99},
          {"pelvis_step_ratio_p99", m.pelvisStepRatioP99}};
}

}  // namespace sp
