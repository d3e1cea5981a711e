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
  added->biasRefused = biased && !pattern_.empty() && bodyMoves;
  return reached ? Grow::kReached : Grow::kAdvanced;
}

std::vector<ob::State*> BiasedRRTConnect::rephase(const std::vector<const ob::State*>& path,
                                                  std::vector<SwingState>& swing,
                                                  const std::vector<bool>& refused) {
  const size_t n = path.size();
  std::vector<ob::State*> out{si_->cloneState(path[0])};
  std::vector<SwingState> outSwing{swing[0]};
  // Body travel left from each state to the end of the path.
  std::vector<double> left(n, 0.0);
  for (size_t i = n - 1; i-- > 0;) left[i] = left[i + 1] + bodyDistance(path[i], path[i + 1]);
  const double blend = 0.5 * pattern_.stride();
  size_t anchor = 0;  // last index where out equals the path
  ob::State* free = si_->cloneState(path[0]);  // the pattern's own track (equals out but in the blend)
  ob::State* next = si_->allocState();
  ob::State* candidate = si_->allocState();
  SwingState state = swing[0];
  const long before = checks();
  for (size_t i = 1; i < n; ++i) {
    SwingState nextState = state;
    si_->copyState(next, path[i]);
    if (bodyDistance(path[i - 1], path[i]) > 1e-9) {
      pattern_.follow(valuesOf(free), valuesOf(next), nextState);
      si_->enforceBounds(next);
    } else {  // the body stands: the pattern does not move the arms
      for (size_t d = 0; d < patternDim_.size(); ++d)
        if (patternDim_[d]) valuesOf(next)[d] = valuesOf(free)[d];
    }
    const double t = std::clamp(left[i] / blend, 0.0, 1.0);
    const double w = t * t * (3 - 2 * t);  // 1 until the last half stride, 0 at the end
    si_->copyState(candidate, path[i]);
    for (size_t d = 0; d < patternDim_.size(); ++d)
      if (patternDim_[d]) valuesOf(candidate)[d] += w * (valuesOf(next)[d] - valuesOf(candidate)[d]);
    const bool onPath = anchor == i - 1;
    const bool same = si_->getStateSpace()->equalStates(candidate, path[i]);
    if (same && onPath) {  // a tree edge: valid
      out.push_back(si_->cloneState(path[i]));
      outSwing.push_back(nextState);
      si_->copyState(free, next);
      state = nextState;
      anchor = i;
      continue;
    }
    // On the path with no blend, the candidate is the Q_new' EXTEND computed from the same state.
    const bool knownRefused = onPath && w == 1.0 && refused[i];
    if (knownRefused) ++stats_.rephaseKnownRefused;
    if (!knownRefused && si_->checkMotion(out.back(), candidate)) {
      ++stats_.rephased;
      out.push_back(si_->cloneState(candidate));
      outSwing.push_back(nextState);
      si_->copyState(free, next);
      state = nextState;
      if (same) anchor = i;
      continue;
    }
    ++stats_.rephaseRefused;
    if (onPath || si_->checkMotion(out.back(), path[i])) {  // the pattern gives way here
      out.push_back(si_->cloneState(path[i]));
      state = pattern_.turned(valuesOf(path[i]), state);
      outSwing.push_back(state);
      si_->copyState(free, path[i]);
      anchor = i;
      continue;
    }
    // Neither: the rest of the path as it was, from the last state it shares with it.
    for (size_t k = out.size(); k-- > anchor + 1;) si_->freeState(out[k]);
    out.resize(anchor + 1);
    outSwing.resize(anchor + 1);
    for (size_t k = anchor + 1; k < n; ++k) {
      out.push_back(si_->cloneState(path[k]));
      outSwing.push_back(swing[k]);
    }
    break;
  }
  stats_.checksRephase += checks() - before;
  si_->freeState(free);
  si_->freeState(next);
  si_->freeState(candidate);
  swing = std::move(outSwing);
  return out;
}

void BiasedRRTConnect::storeSolution(Motion* startSide, Motion* goalSide) {
  std::vector<Motion*> forward;
  for (Motion* m = startSide; m; m = m->parent) forward.push_back(m);
  std::reverse(forward.begin(), forward.end());
  SwingState flip = 0;  // goal-tree states run backward in time
  for (size_t g = 0; g < pattern_.groups().size(); ++g) flip |= (1u << g);
  std::vector<const ob::State*> joined;
  std::vector<bool> refused;
  solutionSwing_.clear();
  for (Motion* m : forward) {
    joined.push_back(m->state);
    solutionSwing_.push_back(m->swing);
    refused.push_back(m->biasRefused);
  }
  // The goal side starts at the node that equals the start side's last state: skip it.
  for (Motion* m = goalSide ? goalSide->parent : nullptr; m; m = m->parent) {
    joined.push_back(m->state);
    solutionSwing_.push_back(m->swing ^ flip);
    refused.push_back(false);  // its bias ran backward in time: the forward one is untried
  }
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  if (pattern_.empty()) {
    for (const ob::State* s : joined) path->append(s);
  } else {
    for (ob::State* s : rephase(joined, solutionSwing_, refused)) {
      path->append(s);
      si_->freeState(s);
    }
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
