#include "stages/legs/leg_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sp {

StatusOr<std::vector<Leg>> legsOfPuppet(const Puppet& puppet) {
  std::vector<Leg> legs;
  for (const Joint& thigh : puppet.joints) {
    if (!thigh.pendulum || thigh.parent == 0 || puppet.joint(thigh.parent).pendulum) continue;
    Leg leg{thigh.id, 0};
    for (const Joint& shin : puppet.joints)
      if (shin.pendulum && shin.parent == thigh.id) leg.shin = shin.id;
    if (leg.shin == 0)
      return Status::badInput("puppet '" + puppet.name + "': pendulum joint " + std::to_string(thigh.id) +
                              " has no pendulum child (a shin)");
    legs.push_back(leg);
  }
  return legs;
}

NamedPolygons sameLayerObstacles(const Scene& scene, const std::string& layer) {
  NamedPolygons obstacles;
  for (const SceneObject& object : scene.objects)
    if (object.layer == layer)
      for (const Polygon& outline : object.outlines) obstacles.emplace_back(object.name, outline);
  return obstacles;
}

namespace {

// A copy of the puppet whose parts (and props) have outlines only on the leg's two joints.
Puppet legOnlyPuppet(const Puppet& puppet, const Leg& leg) {
  Puppet copy = puppet;
  for (Joint& joint : copy.joints)
    if (joint.id != leg.thigh && joint.id != leg.shin) joint.part.outline.clear();
  copy.props.erase(std::remove_if(copy.props.begin(), copy.props.end(),
                                  [&](const ExtraPart& p) { return p.joint != leg.thigh && p.joint != leg.shin; }),
                   copy.props.end());
  copy.dangling.clear();
  return copy;
}

}  // namespace

LegCollisionChecker::LegCollisionChecker(const NamedPolygons& obstacles, const Puppet& puppet, const Leg& leg)
    : leg_(leg), world_(obstacles, legOnlyPuppet(puppet, leg)) {
  const std::vector<Joint>& joints = world_.kinematics().puppet().joints;
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].id == leg.thigh) thighPart_ = j;
    if (joints[j].id == leg.shin) shinPart_ = j;
  }
}

double clampToLimits(const Joint& joint, double angle) { return std::clamp(angle, joint.minAngle, joint.maxAngle); }

namespace {

// m: a pose counts as still colliding only when its proven penetration is at least this deep (far
// above the rounding of the bounds, and a depth at which FCL's answer for two overlapping
// prisms is not in doubt).
constexpr double kProofMargin = 1e-3;

// How far the leg's points can have moved since a search's memory was made, and so how much of
// the depth it proved is left.
class MemoryProof {
 public:
  MemoryProof(const LegSearchMemory* memory, const LegCollisionChecker& checker, const LegSearchSettings& settings,
              const Frame2& hipFrame, double hipAngle)
      : memory_(memory && memory->checker == &checker && memory->gridStep == settings.gridStep &&
                        !memory->depth.empty()
                    ? memory
                    : nullptr) {
    if (!memory_) return;
    const CollisionWorld& world = checker.world();
    thighReach_ = world.partReach(checker.thighPart());
    shinReach_ = world.partReach(checker.shinPart());
    knee_ = checker.puppet().joint(checker.leg().shin).pivot.norm();
    hipMove_ = (hipFrame.translation() - memory_->hip).norm();
    hipTurn_ = std::fabs(std::remainder(hipAngle - memory_->hipAngle, 2 * M_PI));
  }

  // The penetration depth left to the pose at relative angles (thigh, shin) from the nearest pose
  // of the remembered grid, and whether it is the shin's; a negative depth when none is proven.
  std::pair<double, bool> depthAt(double thigh, double shin) const {
    if (!memory_) return {-1, false};
    const LegSearchMemory& m = *memory_;
    const long i = std::lround((thigh - m.startThigh) / m.gridStep), j = std::lround((shin - m.startShin) / m.gridStep);
    if (std::labs(i) > m.bound || std::labs(j) > m.bound) return {-1, false};
    const size_t cell = static_cast<size_t>(i + m.bound) * static_cast<size_t>(2 * m.bound + 1) +
                        static_cast<size_t>(j + m.bound);
    const double depth = m.depth[cell];
    if (depth < 0) return {-1, false};
    const bool byShin = m.byShin[cell] != 0;
    // Every point of the thigh moves at most the hip's move plus its reach times the thigh's
    // turn; one of the shin also turns with the knee and then by the shin's own turn.
    const double thighTurn = hipTurn_ + std::fabs(thigh - (m.startThigh + static_cast<double>(i) * m.gridStep));
    const double shinTurn = thighTurn + std::fabs(shin - (m.startShin + static_cast<double>(j) * m.gridStep));
    const double moved = byShin ? hipMove_ + knee_ * thighTurn + shinReach_ * shinTurn : hipMove_ + thighReach_ * thighTurn;
    return {depth - moved, byShin};
  }

 private:
  const LegSearchMemory* memory_;
  double thighReach_ = 0, shinReach_ = 0, knee_ = 0, hipMove_ = 0, hipTurn_ = 0;
};

}  // namespace

LegSearchResult searchFreeLegPose(const LegCollisionChecker& checker, const Configuration& q, double preferThigh,
                                  double preferShin, const LegSearchSettings& settings, LegSearchMemory* memory) {
  const Leg& leg = checker.leg();
  const Joint& thigh = checker.puppet().joint(leg.thigh);
  const Joint& shin = checker.puppet().joint(leg.shin);
  const int thighIndex = configIndexOfJoint(leg.thigh), shinIndex = configIndexOfJoint(leg.shin);
  const double startThigh = clampToLimits(thigh, q[thighIndex]);
  const double startShin = clampToLimits(shin, q[shinIndex]);
  const int bound = settings.maxDepth, side = 2 * bound + 1;
  const double slack = 1e-12;
  const size_t cells = static_cast<size_t>(side) * static_cast<size_t>(side);

  auto anglesOf = [&](int i, int j) {
    return std::pair<double, double>{startThigh + i * settings.gridStep, startShin + j * settings.gridStep};
  };
  auto insideLimits = [&](int i, int j) {
    auto [a, b] = anglesOf(i, j);
    return a >= thigh.minAngle - slack && a <= thigh.maxAngle + slack && b >= shin.minAngle - slack &&
           b <= shin.maxAngle + slack;
  };
  auto cellOf = [&](int i, int j) { return static_cast<size_t>(i + bound) * side + static_cast<size_t>(j + bound); };

  std::vector<char> visited(cells, 0);
  auto mark = [&](int i, int j) { visited[cellOf(i, j)] = 1; };
  auto seen = [&](int i, int j) { return visited[cellOf(i, j)] != 0; };

  // Only the leg's two frames change from pose to pose: they are made from the thigh's parent's
  // frame at q the way the kinematics makes them (the same operations, so the same bits), the
  // thigh's once per thigh angle, with its answer.
  const CollisionWorld& world = checker.world();
  const std::array<Frame2, kJointCount> frames = world.partFrames(q);
  Frame2 hipFrame = frames[static_cast<size_t>(thigh.parent - 1)];
  hipFrame.translate(thigh.pivot);
  const double hipAngle = std::atan2(hipFrame.linear()(1, 0), hipFrame.linear()(0, 0));
  std::vector<Frame2> thighFrames(static_cast<size_t>(side));
  std::vector<double> thighDepth(static_cast<size_t>(side), 0);
  std::vector<char> thighKnown(static_cast<size_t>(side), 0);
  auto thighAt = [&](int i) -> size_t {
    const size_t t = static_cast<size_t>(i + bound);
    if (!thighKnown[t]) {
      thighFrames[t] = hipFrame;
      thighFrames[t].rotate(anglesOf(i, 0).first);
      thighDepth[t] = world.partPenetration(checker.thighPart(), thighFrames[t]);
      thighKnown[t] = 1;
    }
    return t;
  };

  const MemoryProof proof(memory, checker, settings, hipFrame, hipAngle);
  std::vector<double> depthNow;  // what this search proves, for the next one
  std::vector<char> byShinNow;
  if (memory) {
    depthNow.swap(memory->spareDepth);
    byShinNow.swap(memory->spareByShin);
    depthNow.assign(cells, -1);
    byShinNow.assign(cells, 0);
  }
  auto remember = [&]() {
    if (!memory) return;
    memory->checker = &checker;
    memory->startThigh = startThigh;
    memory->startShin = startShin;
    memory->bound = bound;
    memory->gridStep = settings.gridStep;
    memory->hip = hipFrame.translation();
    memory->hipAngle = hipAngle;
    memory->depth.swap(depthNow);
    memory->byShin.swap(byShinNow);
    memory->spareDepth.swap(depthNow);
    memory->spareByShin.swap(byShinNow);
  };

  LegSearchResult result;
  std::vector<std::pair<int, int>> layer{{0, 0}}, next;
  mark(0, 0);
  for (int depth = 0; depth <= bound && !layer.empty(); ++depth) {
    double bestDistance = std::numeric_limits<double>::infinity();
    for (auto [i, j] : layer) {
      auto [a, b] = anglesOf(i, j);
      const auto [left, byShin] = proof.depthAt(a, b);
      if (left >= kProofMargin) {  // still in the obstacle the last search found it in
        ++result.proven;
        depthNow[cellOf(i, j)] = left;
        byShinNow[cellOf(i, j)] = byShin;
        continue;
      }
      ++result.checks;
      const size_t t = thighAt(i);
      if (thighDepth[t] >= 0) {
        if (memory) depthNow[cellOf(i, j)] = thighDepth[t];
        continue;
      }
      Frame2 shinFrame = thighFrames[t];
      shinFrame.translate(shin.pivot);
      shinFrame.rotate(b);
      const double shinDepth = world.partPenetration(checker.shinPart(), shinFrame);
      if (shinDepth >= 0) {
        if (memory) depthNow[cellOf(i, j)] = shinDepth, byShinNow[cellOf(i, j)] = 1;
        continue;
      }
      const double distance = std::hypot(a - preferThigh, b - preferShin);
      if (distance < bestDistance) {
        bestDistance = distance;
        result.found = true;
        result.thigh = a;
        result.shin = b;
        result.depth = depth;
      }
    }
    if (result.found) break;
    next.clear();
    for (auto [i, j] : layer)
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          const int ni = i + di, nj = j + dj;
          if (std::abs(ni) > bound || std::abs(nj) > bound || seen(ni, nj) || !insideLimits(ni, nj)) continue;
          mark(ni, nj);
          next.emplace_back(ni, nj);
        }
    layer.swap(next);
  }
  remember();
  return result;
}

std::optional<std::pair<double, double>> stopAtContact(const LegCollisionChecker& checker, const Configuration& q,
                                                       double fromThigh, double fromShin) {
  const int ti = configIndexOfJoint(checker.leg().thigh), si = configIndexOfJoint(checker.leg().shin);
  const double toThigh = q[ti], toShin = q[si];
  auto at = [&](double f) {
    Configuration p = q;
    p[ti] = fromThigh + f * (toThigh - fromThigh);
    p[si] = fromShin + f * (toShin - fromShin);
    return p;
  };
  if (!checker.isFree(at(0))) return std::nullopt;
  constexpr int kScan = 8;
  double free = 0, touching = 1;
  for (int i = 1; i <= kScan; ++i) {
    const double f = static_cast<double>(i) / kScan;
    if (!checker.isFree(at(f))) {
      touching = f;
      break;
    }
    free = f;
  }
  const double span = std::max(std::fabs(toThigh - fromThigh), std::fabs(toShin - fromShin));
  while ((touching - free) * span > 1e-4) {
    const double mid = 0.5 * (free + touching);
    (checker.isFree(at(mid)) ? free : touching) = mid;
  }
  return std::make_pair(fromThigh + free * (toThigh - fromThigh), fromShin + free * (toShin - fromShin));
}

}  // namespace sp
