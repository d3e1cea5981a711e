#include "stages/primary/phase_planner.h"

#include "pipeline/interrupt.h"

#include <chrono>
#include <array>
#include <cmath>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "motion/configuration_bounds.h"
#include "motion/seeded_sampler.h"
#include "stages/primary/biased_rrt_connect.h"
#include "stages/primary/puppet_validity.h"

namespace sp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::optional<PlannerKind> plannerKindFromName(const std::string& name) {
  if (name == "biased") return PlannerKind::kBiased;
  if (name == "plain") return PlannerKind::kPlain;
  return std::nullopt;
}

std::string plannerKindName(PlannerKind kind) { return kind == PlannerKind::kBiased ? "biased" : "plain"; }

namespace {

Configuration toConfiguration(const ob::State* s) {
  Configuration q{};
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < kDof; ++i) q[static_cast<size_t>(i)] = v[i];
  return q;
}

void fromConfiguration(const Configuration& q, ob::State* s) {
  double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < kDof; ++i) v[i] = q[static_cast<size_t>(i)];
}

// The puppet's configuration space, with motions validated at a workspace resolution: a motion
// is checked at enough states that no point of the puppet moves more than `resolution` metres
// between two checked states (the same rule whichever joints move, so a swing of the long arms
// is not checked more finely than a walk, nor a turn of the pelvis more coarsely).
class PuppetSpace : public ob::RealVectorStateSpace {
 public:
  PuppetSpace(const Puppet& puppet, double resolution)
      : ob::RealVectorStateSpace(kDof), reach_(puppet), resolution_(resolution), weights_(reach_.weights()) {}
  // Weighted Euclidean distance: an angle counts by the reach it swings (its joint's longest
  // lever), the pelvis's x, y in metres, so the 12 dims are in one unit and the arms' and legs'
  // wide angle ranges do not dominate nearest neighbours and the EXTEND step. Used by both
  // planners (nearest neighbours, step, goal test).
  double distance(const ob::State* s1, const ob::State* s2) const override {
    const double* a = s1->as<StateType>()->values;
    const double* b = s2->as<StateType>()->values;
    double sum = 0;
    for (size_t i = 0; i < kDof; ++i) {
      double d = weights_[i] * (a[i] - b[i]);
      sum += d * d;
    }
    return std::sqrt(sum);
  }
  double getMaximumExtent() const override {
    double sum = 0;
    for (size_t i = 0; i < kDof; ++i) {
      double d = weights_[i] * (bounds_.high[i] - bounds_.low[i]);
      sum += d * d;
    }
    return std::sqrt(sum);
  }
  unsigned int validSegmentCount(const ob::State* s1, const ob::State* s2) const override {
    const double* a = s1->as<StateType>()->values;
    const double* b = s2->as<StateType>()->values;
    const double n = std::ceil(reach_.bound(a, b) / resolution_);
    return longestValidSegmentCountFactor_ * static_cast<unsigned>(std::max(1.0, n));
  }

 private:
  WorkspaceReach reach_;
  double resolution_;
  std::array<double, kDof> weights_;
};

// The state space: configurationBounds with the puppet's workspace-weighted distance.
std::shared_ptr<ob::RealVectorStateSpace> makeSpace(const ConfigurationValidator& validator, double step) {
  // Motions are checked every step / 5 of workspace travel (step is the pelvis's EXTEND step).
  auto space = std::make_shared<PuppetSpace>(validator.world().kinematics().puppet(), step / 5.0);
  space->setBounds(configurationBounds(validator));
  space->setup();
  return space;
}

// Path of a plain RRTConnect solution, with swing states read off the shoulders' direction.
std::vector<Waypoint> plainWaypoints(const og::PathGeometric& path, const SwingPattern& pattern) {
  std::vector<Waypoint> out;
  for (size_t i = 0; i < path.getStateCount(); ++i) out.push_back({toConfiguration(path.getState(i)), {}});
  for (size_t i = 0; i < out.size(); ++i)
    for (auto& g : pattern.groups()) {
      auto lead = static_cast<size_t>(g.dims[0]);
      size_t j = i + 1 < out.size() ? i + 1 : i;
      size_t k = i + 1 < out.size() ? i : (i > 0 ? i - 1 : i);
      out[i].swingForward.push_back(out[j].q[lead] >= out[k].q[lead]);
    }
  return out;
}

}  // namespace

PhasePlan planPhase(const PhaseRequest& request) {
  prepareOmpl();
  PhasePlan plan;
  const ConfigurationValidator& validator = *request.validator;
  if (!validator.valid(request.start)) {
    plan.outcome = PhaseOutcome::kInvalidStart;
    return plan;
  }
  if (!validator.valid(request.goal)) {
    plan.outcome = PhaseOutcome::kInvalidGoal;
    return plan;
  }
  const int restarts = std::max(1, request.settings.restarts);
  const long total = std::max<long>(1, request.settings.iterations);
  for (int attempt = 0; attempt < restarts; ++attempt) {
    AttemptRecord record;
    record.attempt = attempt;
    record.seed = deriveSeed(request.settings.seed, request.phase, attempt);
    record.budget = total / restarts + (attempt < total % restarts ? 1 : 0);
    auto begin = std::chrono::steady_clock::now();

    auto space = makeSpace(validator, request.settings.step);
    useSeededSampler(space, record.seed);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    // Validity as OMPL's DiscreteMotionValidator over our validator would give, same answers and
    // check counts, with collision tests a part's clearance makes unnecessary skipped.
    auto checker = usePuppetValidity(si, validator);
    std::vector<int> patternDims;  // both planners test the swinging parts last (order only)
    for (auto& group : request.pattern.groups()) patternDims.insert(patternDims.end(), group.dims.begin(), group.dims.end());
    checker->testLast(patternDims);
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    fromConfiguration(request.start, start.get());
    fromConfiguration(request.goal, goal.get());
    pdef->setStartAndGoalStates(start, goal);

    ob::PlannerStatus status;
    std::vector<Waypoint> waypoints;
    if (request.kind == PlannerKind::kBiased) {
      auto planner = std::make_shared<BiasedRRTConnect>(si, request.pattern, request.settings.step, record.budget);
      planner->setCheckCounter([c = checker.get()] { return c->checks; });
      planner->setRefusalTest([c = checker.get()] { return c->refusedIndependentlyOfLastDims(); });
      planner->setProblemDefinition(pdef);
      planner->setup();
      status = planner->solve(ob::PlannerTerminationCondition([] { return interruptRequested(); }));
      const BiasedStats& s = planner->stats();
      record.iterations = s.iterations;
      record.startTree = s.startTree;
      record.goalTree = s.goalTree;
      record.biasTaken = s.biasTaken;
      record.biasRefused = s.biasRefused;
      record.checksBiasTaken = s.checksBiasTaken;
      record.checksBiasRefused = s.checksBiasRefused;
      record.checksExtendNew = s.checksExtendNew;
      record.checksConnect = s.checksConnect;
      record.newSkipped = s.newSkipped;
      if (status == ob::PlannerStatus::EXACT_SOLUTION) {
        auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
        const auto& swing = planner->solutionSwing();
        for (size_t i = 0; i < path->getStateCount(); ++i) {
          Waypoint w{toConfiguration(path->getState(i)), {}};
          for (size_t g = 0; g < request.pattern.groups().size(); ++g) w.swingForward.push_back(swing[i] & (1u << g));
          waypoints.push_back(std::move(w));
        }
      }
    } else {
      auto planner = std::make_shared<og::RRTConnect>(si);
      planner->setRange(request.settings.step);
      planner->setProblemDefinition(pdef);
      planner->setup();
      long checksOfTermination = 0;
      const long budget = record.budget;
      // RRTConnect asks the condition once per iteration of its loop: count those.
      status = planner->solve(
          ob::PlannerTerminationCondition([&] { return interruptRequested() || ++checksOfTermination > budget; }));
      record.iterations = std::min(checksOfTermination, budget);
      ob::PlannerData data(si);
      planner->getPlannerData(data);
      for (unsigned i = 0; i < data.numVertices(); ++i)
        (data.getVertex(i).getTag() == 1 ? record.startTree : record.goalTree) += 1;
      if (status == ob::PlannerStatus::EXACT_SOLUTION)
        waypoints = plainWaypoints(*pdef->getSolutionPath()->as<og::PathGeometric>(), request.pattern);
    }
    record.collisionChecks = checker->checks;
    record.partTests = checker->partTests;
    record.partsCertified = checker->partsCertified;
    record.solved = status == ob::PlannerStatus::EXACT_SOLUTION;  // an approximate path does not count
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    plan.attempts.push_back(record);
    if (interruptRequested()) {
      plan.outcome = PhaseOutcome::kInterrupted;
      return plan;
    }
    if (record.solved) {
      plan.outcome = PhaseOutcome::kSolved;
      plan.waypoints = std::move(waypoints);
      return plan;
    }
  }
  plan.outcome = PhaseOutcome::kUnsolved;
  return plan;
}

}  // namespace sp
