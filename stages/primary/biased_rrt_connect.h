// Our planner: RRT-Connect (Kuffner & LaValle, "RRT-Connect: An efficient approach to
// single-query path planning", ICRA 2000) with the motion-pattern-biased EXTEND of Li & Hsu
// (section 4.2): every node carries a swing state; after Q_new is computed toward Q_rand the
// pattern dims are moved along the swing instead (Q_new'), which is kept when it and the motion
// to it are valid, else Q_new is kept (unchecked and refused when the reason Q_new' was refused
// does not involve the pattern dims, see setRefusalTest). The goal tree grows backward in time,
// so its swing phase does not continue the start tree's where the two meet: the joined path is
// re-phased, the pattern run forward along it from the start (see rephase). Works on any
// RealVectorStateSpace whose dims 0 and 1 are the body's position.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include "motion/swing_pattern.h"

namespace sp {

// What one solve() did.
struct BiasedStats {
  long iterations = 0;      // EXTEND/CONNECT rounds
  size_t startTree = 0;     // nodes in the tree rooted at the start
  size_t goalTree = 0;      // nodes in the tree rooted at the goal
  long biasTaken = 0;       // Q_new' kept
  long biasRefused = 0;     // Q_new' invalid, Q_new kept instead
  // Where the validity checks went (only counted when a check counter is set).
  long checksBiasTaken = 0;    // checking Q_new' and the motion to it, kept
  long checksBiasRefused = 0;  // checking Q_new' and the motion to it, refused
  long checksExtendNew = 0;    // checking Q_new (EXTEND, no bias or after a refusal)
  long checksConnect = 0;      // every check made by CONNECT steps
  long connectSteps = 0;       // CONNECT steps
  long newSkipped = 0;         // Q_new not checked: the refusal of Q_new' holds for it too
  long rephased = 0;           // states of the solution path whose pattern dims the re-phase moved
  long rephaseRefused = 0;     // re-phased states refused (the path's own state kept there)
  long rephaseKnownRefused = 0;  // of those, refused unchecked: the start tree's EXTEND refused them
  long checksRephase = 0;      // checks made by the re-phase
};

class BiasedRRTConnect : public ompl::base::Planner {
 public:
  // range: the EXTEND step; iterations: the budget of rounds for one solve().
  BiasedRRTConnect(const ompl::base::SpaceInformationPtr& si, SwingPattern pattern, double range,
                   long iterations);
  ~BiasedRRTConnect() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  const BiasedStats& stats() const { return stats_; }
  // Reads the validity checker's running count (for the check breakdown in the stats).
  void setCheckCounter(std::function<long()> counter) { checkCounter_ = std::move(counter); }
  // Asked right after the motion to Q_new' was refused: true when that refusal does not depend on
  // the pattern dims (the end state touched with a part the pattern does not move), so Q_new,
  // which differs from Q_new' only there, is refused too and need not be checked.
  void setRefusalTest(std::function<bool()> test) { refusalHoldsForNew_ = std::move(test); }
  // Swing state of each state of the last solution path, in path order (time forward).
  const std::vector<SwingState>& solutionSwing() const { return solutionSwing_; }

 private:
  // A tree node.
  struct Motion {
    ompl::base::State* state = nullptr;
    Motion* parent = nullptr;
    SwingState swing = 0;
    bool biasRefused = false;  // Q_new, kept because Q_new' from the parent was refused
  };
  using Tree = std::shared_ptr<ompl::NearestNeighbors<Motion*>>;
  enum class Grow { kTrapped, kAdvanced, kReached };

  // One EXTEND step from `near` toward `target`; `added` is the new node when not trapped.
  Grow extend(Tree& tree, Motion* near, const ompl::base::State* target, bool biased, Motion*& added);
  Motion* addMotion(Tree& tree, const ompl::base::State* state, Motion* parent, SwingState swing);
  // Whether two states agree in every dim the pattern does not move.
  bool sameOutsidePattern(const ompl::base::State* a, const ompl::base::State* b) const;
  // Distance between the body positions (dims 0, 1) of two states.
  double bodyDistance(const ompl::base::State* a, const ompl::base::State* b) const;
  void storeSolution(Motion* startSide, Motion* goalSide);
  // The joined path with its swing continuous across the junction: the pattern runs forward in
  // time from the start along the path's body motion, as EXTEND would have moved it, each
  // re-phased state kept when the motion to it from the path's previous state is valid (else
  // the path's own state, when the motion to that is valid; else the rest of the path as it
  // was). Over the last half stride the arms blend into the path's own ones, so the path still
  // ends at the goal. `swing` (in: the nodes' states, time forward) is updated to match.
  // `refused[i]`: path[i] is a start-tree node kept after its Q_new' was refused (the same
  // re-phased state from the same predecessor is refused without a second check).
  std::vector<ompl::base::State*> rephase(const std::vector<const ompl::base::State*>& path,
                                          std::vector<SwingState>& swing, const std::vector<bool>& refused);
  void freeTrees();

  SwingPattern pattern_;
  double range_;
  long budget_;
  ompl::base::StateSamplerPtr sampler_;
  Tree startTree_, goalTree_;
  std::vector<Motion*> motions_;  // owns every node
  ompl::base::State* scratchNew_ = nullptr;
  ompl::base::State* scratchBiased_ = nullptr;
  BiasedStats stats_;
  std::function<long()> checkCounter_;
  std::function<bool()> refusalHoldsForNew_;
  std::vector<bool> patternDim_;  // per configuration dim: moved by the pattern
  bool inConnect_ = false;
  long checks() const { return checkCounter_ ? checkCounter_() : 0; }
  std::vector<SwingState> solutionSwing_;
  std::pair<Motion*, Motion*> connection_{nullptr, nullptr};
};

}  // namespace sp
