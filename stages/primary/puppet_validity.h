// Validity of the puppet's states and straight motions for OMPL, shared by both planners.
//
// States are valid as ConfigurationValidator::valid says. Motions are checked exactly as OMPL's
// DiscreteMotionValidator checks them: the end state first, then the states at i / n (n from the
// space's validSegmentCount) in the same bisection order, stopping at the first invalid one, each
// state counted as one check. The answers and the counts are the same; what is saved is work
// inside a check: every part checked on a motion leaves a lower bound on its distance to the
// obstacles (a clearance), and a later state of the same motion at which the part cannot have
// moved that far (WorkspaceReach bounds how far any point of a part moves) needs no collision test
// for that part. Clearances of motion end states and single states are kept, so the next motion
// from such a state (a tree node) starts with them.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "motion/configuration_validator.h"

namespace sp {

// How far any point of the puppet can move along a straight motion in configuration space: the
// pelvis's travel plus, per joint on a part's chain, the joint's turn times the longest reach
// from that joint to any point of the part (pivot offsets down the chain plus the part's own
// radius); the maximum over the parts. A bound, not an estimate: linear interpolation of the
// angles moves no point of the part faster than this.
class WorkspaceReach {
 public:
  explicit WorkspaceReach(const Puppet& puppet);
  // Over all parts.
  double bound(const double* a, const double* b) const;
  // For one part (joint order).
  double partBound(size_t part, const double* a, const double* b) const;
  size_t partCount() const { return chains_.size(); }
  // Whether configuration dim `dim` moves the part (the pelvis's x and y move every part).
  bool partMovesWith(size_t part, int dim) const;
  // Per configuration dim: 1 for the pelvis's x and y, else the joint's longest reach, m.
  std::array<double, kDof> weights() const;

 private:
  using Chain = std::vector<std::pair<int, double>>;  // (configuration dim, reach in m)
  std::vector<Chain> chains_;
};

// The checks behind both OMPL adapters below; one per planning attempt (not thread-safe).
class PuppetValidity {
 public:
  PuppetValidity(const ompl::base::SpaceInformation* si, const ConfigurationValidator& validator);
  ~PuppetValidity();
  PuppetValidity(const PuppetValidity&) = delete;
  PuppetValidity& operator=(const PuppetValidity&) = delete;

  // ConfigurationValidator::valid, counted as one check.
  bool validState(const ompl::base::State* s);
  // OMPL's DiscreteMotionValidator::checkMotion(s1, s2), with the same answer and count.
  bool validMotion(const ompl::base::State* s1, const ompl::base::State* s2);

  // Tests the parts that move with any of these configuration dims after the others (only the
  // order of the tests changes, so a contact of the others is the one found first).
  void testLast(const std::vector<int>& dims);
  // True when the last motion checked was refused at its end state, at a part that does not
  // move with any dim given to testLast: any state with the same other dims is invalid too.
  bool refusedIndependentlyOfLastDims() const { return refusedAtEnd_ && failedPart_ >= 0 && !late_[failedPart_]; }

  long checks = 0;           // states checked, as OMPL's validators would count them
  long partTests = 0;        // part-against-obstacles tests made (the work)
  long partsCertified = 0;   // part tests a clearance made unnecessary

 private:
  using Clearances = std::array<double, kJointCount>;
  struct Anchor {
    double t;
    double clearance;
  };
  struct KeyHash {
    size_t operator()(const Configuration& q) const;
  };
  // Checks the state q at fraction t of the current motion; fills `out` with a clearance per part.
  bool checkAt(const Configuration& q, double t, Clearances& out);
  void remember(const Configuration& q, const Clearances& c);

  ompl::base::StateSpacePtr space_;
  const ConfigurationValidator& validator_;
  WorkspaceReach reach_;
  std::vector<size_t> partJoint_;                 // joint id - 1 of each part (joint order)
  std::vector<size_t> order_;                     // parts in the order they are tested
  std::vector<bool> late_;                        // per part: moves with a testLast dim
  int failedPart_ = -1;                           // part found touching by the last check, else -1
  bool refusedAtEnd_ = false;
  std::array<double, kJointCount> sweep_{};       // per part, over the current motion
  std::array<std::vector<Anchor>, kJointCount> anchors_;
  std::unordered_map<Configuration, Clearances, KeyHash> known_;
  ompl::base::State* test_ = nullptr;
  std::vector<std::pair<int, int>> queue_;
};

class PuppetStateChecker : public ompl::base::StateValidityChecker {
 public:
  PuppetStateChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<PuppetValidity> validity)
      : ompl::base::StateValidityChecker(si), validity_(std::move(validity)) {}
  bool isValid(const ompl::base::State* state) const override { return validity_->validState(state); }

 private:
  std::shared_ptr<PuppetValidity> validity_;
};

class PuppetMotionValidator : public ompl::base::MotionValidator {
 public:
  PuppetMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<PuppetValidity> validity)
      : ompl::base::MotionValidator(si), validity_(std::move(validity)) {}
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  // As DiscreteMotionValidator's (states in order, last valid one reported); no clearances.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  std::shared_ptr<PuppetValidity> validity_;
};

// Installs both on `si` (before si->setup()); returns the shared counters.
std::shared_ptr<PuppetValidity> usePuppetValidity(const ompl::base::SpaceInformationPtr& si,
                                                  const ConfigurationValidator& validator);

}  // namespace sp
