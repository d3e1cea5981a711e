#include "stages/secondary/path_smoothing.h"

#include "motion/configuration_bounds.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "motion/seeded_sampler.h"

namespace sp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string smoothingLevelName(SmoothingLevel level) {
  switch (level) {
    case SmoothingLevel::kShortcutAndSpline: return "shortcut+bspline";
    case SmoothingLevel::kShortcut: return "shortcut";
    case SmoothingLevel::kNone: return "none";
  }
  return "none";
}

namespace {

// OMPL's validity checker over our validator.
class ValidatorChecker : public ob::StateValidityChecker {
 public:
  ValidatorChecker(const ob::SpaceInformationPtr& si, const ConfigurationValidator& validator)
      : ob::StateValidityChecker(si), validator_(validator) {}
  bool isValid(const ob::State* state) const override {
    const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    Configuration q{};
    for (int i = 0; i < kDof; ++i) q[static_cast<size_t>(i)] = v[i];
    return validator_.valid(q);
  }

 private:
  const ConfigurationValidator& validator_;
};

// OMPL's simplifier with its random number generator seeded explicitly.
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// The 12-DOF space: pelvis on the screen, angles inside their limits (as the planner's).
ob::SpaceInformationPtr makeSpaceInformation(const ConfigurationValidator& validator, double resolution) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(kDof);
  space->setBounds(configurationBounds(validator));
  space->setup();
  space->setLongestValidSegmentFraction(resolution / space->getMaximumExtent());
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidatorChecker>(si, validator));
  si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
  si->setup();
  return si;
}

}  // namespace

std::vector<Configuration> smoothPath(const std::vector<Configuration>& path, const ConfigurationValidator& validator,
                                      SmoothingLevel level, std::uint32_t seed, double resolution) {
  if (level == SmoothingLevel::kNone || path.size() < 3) return path;
  prepareOmpl();
  auto si = makeSpaceInformation(validator, resolution);
  og::PathGeometric geometric(si);
  ob::State* scratch = si->allocState();
  for (auto& q : path) {
    double* v = scratch->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < kDof; ++i) v[i] = q[static_cast<size_t>(i)];
    geometric.append(scratch);
  }
  si->freeState(scratch);

  SeededSimplifier simplifier(si, seed);
  simplifier.reduceVertices(geometric);
  simplifier.shortcutPath(geometric);
  simplifier.reduceVertices(geometric);
  if (level == SmoothingLevel::kShortcutAndSpline) simplifier.smoothBSpline(geometric, 4);

  std::vector<Configuration> out;
  for (size_t k = 0; k < geometric.getStateCount(); ++k) {
    const double* v = geometric.getState(k)->as<ob::RealVectorStateSpace::StateType>()->values;
    Configuration q{};
    for (int i = 0; i < kDof; ++i) q[static_cast<size_t>(i)] = v[i];
    out.push_back(q);
  }
  out.front() = path.front();  // the key frames stay exactly where they were
  out.back() = path.back();
  return out;
}

}  // namespace sp
