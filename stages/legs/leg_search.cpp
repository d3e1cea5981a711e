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
    : leg_(leg), world_(obstacles, legOnlyPuppet(puppet, leg)) {}

double clampToLimits(const Joint& joint, double angle) { return std::clamp(angle, joint.minAngle, joint.maxAngle); }

LegSearchResult searchFreeLegPose(const LegCollisionChecker& checker, const Configuration& q, double preferThigh,
                                  double preferShin, const LegSearchSettings& settings) {
  const Leg& leg = checker.leg();
  const Joint& thigh = checker.puppet().joint(leg.thigh);
  const Joint& shin = checker.puppet().joint(leg.shin);
  const int thighIndex = configIndexOfJoint(leg.thigh), shinIndex = configIndexOfJoint(leg.shin);
  const double startThigh = clampToLimits(thigh, q[thighIndex]);
  const double startShin = clampToLimits(shin, q[shinIndex]);
  const int bound = settings.maxDepth, side = 2 * bound + 1;
  const double slack = 1e-12;

  auto anglesOf = [&](int i, int j) {
    return std::pair<double, double>{startThigh + i * settings.gridStep, startShin + j * settings.gridStep};
  };
  auto insideLimits = [&](int i, int j) {
    auto [a, b] = anglesOf(i, j);
    return a >= thigh.minAngle - slack && a <= thigh.maxAngle + slack && b >= shin.minAngle - slack &&
           b <= shin.maxAngle + slack;
  };

  std::vector<char> visited(static_cast<size_t>(side) * side, 0);
  auto mark = [&](int i, int j) { visited[static_cast<size_t>(i + bound) * side + (j + bound)] = 1; };
  auto seen = [&](int i, int j) { return visited[static_cast<size_t>(i + bound) * side + (j + bound)] != 0; };

  LegSearchResult result;
  std::vector<std::pair<int, int>> layer{{0, 0}}, next;
  mark(0, 0);
  Configuration probe = q;
  for (int depth = 0; depth <= bound && !layer.empty(); ++depth) {
    double bestDistance = std::numeric_limits<double>::infinity();
    for (auto [i, j] : layer) {
      auto [a, b] = anglesOf(i, j);
      probe[thighIndex] = a;
      probe[shinIndex] = b;
      ++result.checks;
      if (!checker.isFree(probe)) continue;
      const double distance = std::hypot(a - preferThigh, b - preferShin);
      if (distance < bestDistance) {
        bestDistance = distance;
        result.found = true;
        result.thigh = a;
        result.shin = b;
        result.depth = depth;
      }
    }
    if (result.found) return result;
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
  return result;
}

}  // namespace sp
