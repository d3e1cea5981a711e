// The paper's Figure 5: a free-flying 3-DOF robot (x, y, theta) whose theta should swing back and
// forth. The biased EXTEND makes theta follow the swing where it is free and give way where a
// low passage blocks it.
#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "motion/seeded_sampler.h"
#include "stages/primary/biased_rrt_connect.h"
#include "stages/primary/periodicity.h"

namespace sp {
namespace {

namespace ob = ompl::base;

constexpr double kSwing = 0.5;      // theta swings in [-0.5, 0.5]
constexpr double kBlocked = 0.12;   // inside the passage |theta| must stay below this

// Valid everywhere, except that theta is limited inside x in [1.5, 2.5] when `blocked`.
bool robotValid(const ob::State* s, bool blocked) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return !(blocked && v[0] >= 1.5 && v[0] <= 2.5 && std::fabs(v[2]) > kBlocked);
}

struct RobotRun {
  std::vector<std::array<double, 3>> path;
  BiasedStats stats;
  bool solved = false;
};

RobotRun planRobot(bool blocked, std::uint32_t seed) {
  prepareOmpl();
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, 0); bounds.setHigh(0, 4);
  bounds.setLow(1, 0); bounds.setHigh(1, 1);
  bounds.setLow(2, -1); bounds.setHigh(2, 1);
  space->setBounds(bounds);
  useSeededSampler(space, seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([blocked](const ob::State* s) { return robotValid(s, blocked); });
  si->setStateValidityCheckingResolution(0.002);
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space), goal(space);
  start[0] = 0.2; start[1] = 0.5; start[2] = 0;
  goal[0] = 3.8; goal[1] = 0.5; goal[2] = 0;
  pdef->setStartAndGoalStates(start, goal);
  SwingPattern pattern({{{2}, {{-kSwing, kSwing}}, true}}, 0.8);
  auto planner = std::make_shared<BiasedRRTConnect>(si, pattern, 0.05, 20000);
  planner->setProblemDefinition(pdef);
  planner->setup();
  RobotRun run;
  run.solved = planner->solve(ob::PlannerTerminationCondition([] { return false; })) ==
               ob::PlannerStatus::EXACT_SOLUTION;
  run.stats = planner->stats();
  if (!run.solved) return run;
  auto* path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  for (size_t i = 0; i < path->getStateCount(); ++i) {
    const double* v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
    run.path.push_back({v[0], v[1], v[2]});
  }
  return run;
}

JointTrack thetaTrack(const RobotRun& run, double xFrom, double xTo) {
  JointTrack t;
  for (size_t i = 0; i < run.path.size(); ++i) {
    const auto& p = run.path[i];
    if (p[0] < xFrom || p[0] > xTo) continue;
    double step = t.s.empty() ? 0 : std::hypot(p[0] - run.path[i - 1][0], p[1] - run.path[i - 1][1]);
    t.s.push_back(t.s.empty() ? 0 : t.s.back() + step);
    t.value.push_back(p[2]);
  }
  return t;
}

TEST(Figure5Robot, ThetaFollowsTheSwingWhenFree) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    RobotRun run = planRobot(false, seed);
    ASSERT_TRUE(run.solved) << "seed " << seed;
    EXPECT_GT(run.stats.biasTaken, 0);
    EXPECT_EQ(run.stats.biasRefused, 0) << "nothing blocks the swing";
    Periodicity p = measurePeriodicity(thetaTrack(run, 0, 4));
    EXPECT_TRUE(p.periodic()) << "seed " << seed << ": share " << p.powerShare << " cycles " << p.dominantCycles;
    EXPECT_GT(p.amplitude, 0.8 * kSwing);
    EXPECT_GE(p.cyclesPerMetre * 3.6, 3.0) << "at least three full swings over the walk";
  }
}

// The swing theta(s) should have after s metres of body travel from the start: up from 0 at the
// pattern's pace, turning at +-kSwing.
double swingAt(double s, double stride) {
  const double rate = 4 * kSwing / stride;
  const double u = std::fmod(rate * s + kSwing, 4 * kSwing);
  return u <= 2 * kSwing ? u - kSwing : 3 * kSwing - u;
}

TEST(Figure5Robot, ThetaKeepsItsPhaseAcrossTheJunctionOfTheTrees) {
  // The goal tree grows backward in time; the joined path must still swing in one phase from
  // start to goal (up to the last half stride, where it settles into the goal's theta).
  const double stride = 0.8;
  for (std::uint32_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    RobotRun run = planRobot(false, seed);
    ASSERT_TRUE(run.solved) << "seed " << seed;
    std::vector<double> s{0};
    for (size_t i = 1; i < run.path.size(); ++i)
      s.push_back(s.back() + std::hypot(run.path[i][0] - run.path[i - 1][0], run.path[i][1] - run.path[i - 1][1]));
    double worst = 0;
    size_t worstAt = 0;
    for (size_t i = 0; i < run.path.size(); ++i) {
      if (s.back() - s[i] < stride / 2) break;
      double off = std::fabs(run.path[i][2] - swingAt(s[i], stride));
      if (off > worst) worst = off, worstAt = i;
    }
    EXPECT_LT(worst, 1e-6) << "seed " << seed << ": theta leaves the swing's phase at state " << worstAt << " of "
                           << run.path.size() << " (s = " << s[worstAt] << " of " << s.back() << " m)";
    EXPECT_NEAR(run.path.back()[0], 3.8, 1e-12);
    EXPECT_NEAR(run.path.back()[2], 0.0, 1e-12) << "the path still ends at the goal";
    std::vector<double> theta;
    for (auto& p : run.path) theta.push_back(p[2]);
    EXPECT_TRUE(autocorrelationPeak(theta).periodic()) << "seed " << seed;
  }
}

TEST(Figure5Robot, ThetaGivesWayWhenBlockedAndResumesAfter) {
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    RobotRun run = planRobot(true, seed);
    ASSERT_TRUE(run.solved) << "seed " << seed;
    EXPECT_GT(run.stats.biasRefused, 0) << "the swing must be refused in the passage";
    double inside = 0;
    for (auto& p : run.path)
      if (p[0] > 1.6 && p[0] < 2.4) inside = std::max(inside, std::fabs(p[2]));
    EXPECT_LE(inside, kBlocked + 1e-9);
    Periodicity after = measurePeriodicity(thetaTrack(run, 2.6, 4));
    EXPECT_GT(after.amplitude, 0.6 * kSwing) << "seed " << seed << ": the swing resumes after the passage";
  }
}

}  // namespace
}  // namespace sp
