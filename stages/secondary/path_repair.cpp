#include "stages/secondary/path_repair.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "motion/seeded_sampler.h"
#include "stages/secondary/motion_check.h"
#include "stages/secondary/ompl_space.h"

namespace sp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// A path from u to v (both valid) whose motions are valid at the space's resolution, without u.
std::optional<std::vector<Configuration>> detour(const Configuration& u, const Configuration& v,
                                                 const ConfigurationValidator& validator,
                                                 const PoseInterpolator& interpolator, std::uint32_t seed,
                                                 double resolution, long iterations) {
  auto si = makeSecondarySpace(validator, resolution);
  useSeededSampler(si->getStateSpace(), seed);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  setState(u, start.get());
  setState(v, goal.get());
  pdef->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(std::max(2 * resolution, interpolator.distance(u, v)));
  planner->setProblemDefinition(pdef);
  planner->setup();
  long asked = 0;  // RRTConnect asks the condition once per iteration: a count, never the clock
  ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition([&] { return ++asked > iterations; }));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  SeededSimplifier simplifier(si, seed);  // the tree's zigzag goes: the detour hugs the way it replaces
  simplifier.reduceVertices(path);
  simplifier.shortcutPath(path);
  std::vector<Configuration> out;
  for (size_t i = 1; i < path.getStateCount(); ++i) out.push_back(configurationOf(path.getState(i)));
  out.back() = v;
  return out;
}

}  // namespace

std::optional<std::vector<Configuration>> repairPath(const std::vector<Configuration>& path,
                                                     const ConfigurationValidator& validator,
                                                     const PoseInterpolator& interpolator, std::uint32_t seed,
                                                     double resolution, long iterations) {
  if (path.empty()) return path;
  for (const Configuration& q : path)
    if (!validator.valid(q)) return std::nullopt;
  prepareOmpl();
  std::vector<Configuration> out{path.front()};
  int stretch = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Configuration &a = path[i - 1], &b = path[i];
    const int steps = motionCheckSteps(interpolator, a, b, resolution);
    auto sample = [&](int k) { return interpolator.interpolate(a, b, static_cast<double>(k) / steps); };
    int kept = 0;  // the last checked pose of this segment that is in `out` (0: a)
    for (int k = 1; k < steps; ++k) {
      if (validator.valid(sample(k))) continue;
      // The stretch of invalid checked poses from k, between the valid ones either side.
      int last = k;
      while (last + 1 < steps && !validator.valid(sample(last + 1))) ++last;
      const Configuration u = sample(k - 1), v = sample(last + 1);
      if (k - 1 > kept) out.push_back(u);
      auto around = detour(u, v, validator, interpolator, deriveSeed(seed, stretch++, 211), resolution, iterations);
      if (!around) return std::nullopt;
      around->pop_back();  // v comes next, as a checked pose or as b
      out.insert(out.end(), around->begin(), around->end());
      if (last + 1 < steps) out.push_back(v);
      kept = last + 1;
      k = last + 1;
    }
    out.push_back(b);
  }
  if (firstMotionFault(validator, interpolator, out, resolution)) return std::nullopt;
  return out;
}

}  // namespace sp
