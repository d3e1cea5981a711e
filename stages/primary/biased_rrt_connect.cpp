#include "stages/primary/biased_rrt_connect.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/geometric/PathGeometric.h>

namespace sp {

namespace ob = ompl::base;

namespace {

double* valuesOf(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* valuesOf(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

}  // namespace

BiasedRRTConnect::BiasedRRTConnect(const ob::SpaceInformationPtr& si, SwingPattern pattern, double range,
                                   long iterations)
    : ob::Planner(si, "BiasedRRTConnect"), pattern_(std::move(pattern)), range_(range), budget_(iterations) {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.directed = true;
}

BiasedRRTConnect::~BiasedRRTConnect() { freeTrees(); }

void BiasedRRTConnect::freeTrees() {
  for (Motion* m : motions_) {
    si_->freeState(m->state);
    delete m;
  }
  motions_.clear();
  if (scratchNew_) si_->freeState(scratchNew_);
  if (scratchBiased_) si_->freeState(scratchBiased_);
  scratchNew_ = scratchBiased_ = nullptr;
  if (startTree_) startTree_->clear();
  if (goalTree_) goalTree_->clear();
}

void BiasedRRTConnect::clear() {
  ob::Planner::clear();
  freeTrees();
  sampler_.reset();
  stats_ = {};
  solutionSwing_.clear();
  connection_ = {nullptr, nullptr};
}

double BiasedRRTConnect::bodyDistance(const ob::State* a, const ob::State* b) const {
  const double* va = valuesOf(a);
  const double* vb = valuesOf(b);
  return std::hypot(va[0] - vb[0], va[1] - vb[1]);
}

BiasedRRTConnect::Motion* BiasedRRTConnect::addMotion(Tree& tree, const ob::State* state, Motion* parent,
                                                      SwingState swing) {
  auto* m = new Motion;
  m->state = si_->cloneState(state);
  m->parent = parent;
  m->swing = swing;
  motions_.push_back(m);
  tree->add(m);
  return m;
}

bool BiasedRRTConnect::sameOutsidePattern(const ob::State* a, const ob::State* b) const {
  const double* va = valuesOf(a);
  const double* vb = valuesOf(b);
  for (size_t i = 0; i < patternDim_.size(); ++i)
    if (!patternDim_[i] && va[i] != vb[i]) return false;
  return true;
}

BiasedRRTConnect::Grow BiasedRRTConnect::extend(Tree& tree, Motion* near, const ob::State* target, bool biased,
                                                Motion*& added) {
  added = nullptr;
  double d = si_->distance(near->state, target);
  bool reached = d <= range_;
  if (reached) si_->copyState(scratchNew_, target);
  else si_->getStateSpace()->interpolate(near->state, target, range_ / d, scratchNew_);

  const bool bodyMoves = bodyDistance(near->state, scratchNew_) > 1e-9;
  if (biased && !pattern_.empty() && bodyMoves) {
    si_->copyState(scratchBiased_, scratchNew_);
    SwingState swing = near->swing;
    pattern_.follow(valuesOf(near->state), valuesOf(scratchBiased_), swing);
    si_->enforceBounds(scratchBiased_);
    const long before = checks();
    const bool ok = si_->checkMotion(near->state, scratchBiased_);
    (ok ? stats_.checksBiasTaken : stats_.checksBiasRefused) += checks() - before;
    if (ok) {
      ++stats_.biasTaken;
      added = addMotion(tree, scratchBiased_, near, swing);
      return reached && si_->distance(scratchBiased_, target) < 1e-12 ? Grow::kReached : Grow::kAdvanced;
    }
    ++stats_.biasRefused;
    if (refusalHoldsForNew_ && sameOutsidePattern(scratchBiased_, scratchNew_) && refusalHoldsForNew_()) {
      ++stats_.newSkipped;
      return Grow::kTrapped;
    }
  }
  const long before = checks();
  const bool ok = si_->checkMotion(near->state, scratchNew_);
  if (!inConnect_) stats_.checksExtendNew += checks() - before;
  if (!ok) return Grow::kTrapped;
  added = addMotion(tree, scratchNew_, near, pattern_.empty() ? near->swing : pattern_.turned(valuesOf(scratchNew_), near->swing));
  return reached ? Grow::kReached : Grow::kAdvanced;
}

void BiasedRRTConnect::storeSolution(Motion* startSide, Motion* goalSide) {
  std::vector<Motion*> forward;
  for (Motion* m = startSide; m; m = m->parent) forward.push_back(m);
  std::reverse(forward.begin(), forward.end());
  SwingState flip = 0;  // goal-tree states run backward in time
  for (size_t g = 0; g < pattern_.groups().size(); ++g) flip |= (1u << g);
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  solutionSwing_.clear();
  for (Motion* m : forward) {
    path->append(m->state);
    solutionSwing_.push_back(m->swing);
  }
  // The goal side starts at the node that equals the start side's last state: skip it.
  for (Motion* m = goalSide ? goalSide->parent : nullptr; m; m = m->parent) {
    path->append(m->state);
    solutionSwing_.push_back(m->swing ^ flip);
  }
  pdef_->addSolutionPath(path, false, 0.0, getName());
}

ob::PlannerStatus BiasedRRTConnect::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
  if (!goal) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  if (!startTree_) {
    startTree_ = std::make_shared<ompl::NearestNeighborsGNATNoThreadSafety<Motion*>>();
    goalTree_ = std::make_shared<ompl::NearestNeighborsGNATNoThreadSafety<Motion*>>();
    auto distance = [this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); };
    startTree_->setDistanceFunction(distance);
    goalTree_->setDistanceFunction(distance);
  }
  if (!scratchNew_) scratchNew_ = si_->allocState();
  if (!scratchBiased_) scratchBiased_ = si_->allocState();
  if (!sampler_) sampler_ = si_->allocStateSampler();
  patternDim_.assign(si_->getStateDimension(), false);
  for (auto& group : pattern_.groups())
    for (int d : group.dims) patternDim_[static_cast<size_t>(d)] = true;

  const SwingState initial = pattern_.initialState();
  while (const ob::State* st = pis_.nextStart()) addMotion(startTree_, st, nullptr, initial);
  if (startTree_->size() == 0) return ob::PlannerStatus::INVALID_START;
  if (goalTree_->size() == 0)
    if (const ob::State* g = pis_.nextGoal(ptc)) addMotion(goalTree_, g, nullptr, initial);
  while (const ob::State* g = pis_.nextGoal()) addMotion(goalTree_, g, nullptr, initial);
  if (goalTree_->size() == 0) return ob::PlannerStatus::INVALID_GOAL;

  ob::State* random = si_->allocState();
  auto* probe = new Motion;
  probe->state = random;
  bool startTurn = true;
  bool solved = false;
  while (!solved && stats_.iterations < budget_ && !ptc) {
    ++stats_.iterations;
    Tree& a = startTurn ? startTree_ : goalTree_;
    Tree& b = startTurn ? goalTree_ : startTree_;
    sampler_->sampleUniform(random);
    Motion* added = nullptr;
    if (extend(a, a->nearest(probe), random, true, added) != Grow::kTrapped) {
      // CONNECT: step the other tree toward the new node until it is reached or trapped. The
      // pattern biases these steps too while the body is more than a step away; the last
      // stretch is straight so the trees can meet exactly.
      probe->state = added->state;
      Motion* near = b->nearest(probe);
      probe->state = random;
      Motion* reachedBy = nullptr;
      const long connectBefore = checks();
      const BiasedStats saved = stats_;
      inConnect_ = true;
      for (;;) {
        ++stats_.connectSteps;
        bool biasNow = bodyDistance(near->state, added->state) > range_;
        Motion* step = nullptr;
        Grow g = extend(b, near, added->state, biasNow, step);
        if (g == Grow::kTrapped) break;
        near = step;
        if (g == Grow::kReached) {
          reachedBy = step;
          break;
        }
      }
      inConnect_ = false;
      stats_.checksConnect += checks() - connectBefore;
      stats_.checksBiasTaken = saved.checksBiasTaken;
      stats_.checksBiasRefused = saved.checksBiasRefused;
      if (reachedBy) {
        Motion* startSide = startTurn ? added : reachedBy;
        Motion* goalSide = startTurn ? reachedBy : added;
        connection_ = {startSide, goalSide};
        storeSolution(startSide, goalSide);
        solved = true;
      }
    }
    startTurn = !startTurn;
  }
  delete probe;
  si_->freeState(random);
  stats_.startTree = startTree_->size();
  stats_.goalTree = goalTree_->size();
  return solved ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
}

void BiasedRRTConnect::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  std::vector<Motion*> start, goal;
  if (startTree_) startTree_->list(start);
  if (goalTree_) goalTree_->list(goal);
  for (Motion* m : start) {
    if (!m->parent) data.addStartVertex(ob::PlannerDataVertex(m->state, 1));
    else data.addEdge(ob::PlannerDataVertex(m->parent->state, 1), ob::PlannerDataVertex(m->state, 1));
  }
  for (Motion* m : goal) {
    if (!m->parent) data.addGoalVertex(ob::PlannerDataVertex(m->state, 2));
    else data.addEdge(ob::PlannerDataVertex(m->state, 2), ob::PlannerDataVertex(m->parent->state, 2));
  }
  if (connection_.first && connection_.second)
    data.addEdge(ob::PlannerDataVertex(connection_.first->state, 1), ob::PlannerDataVertex(connection_.second->state, 2));
}

}  // namespace sp
