#include "stages/secondary/ompl_space.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "motion/configuration_bounds.h"

namespace sp {

namespace ob = ompl::base;

namespace {

// OMPL's validity checker over our validator.
class ValidatorChecker : public ob::StateValidityChecker {
 public:
  ValidatorChecker(const ob::SpaceInformationPtr& si, const ConfigurationValidator& validator)
      : ob::StateValidityChecker(si), validator_(validator) {}
  bool isValid(const ob::State* state) const override { return validator_.valid(configurationOf(state)); }

 private:
  const ConfigurationValidator& validator_;
};

}  // namespace

Configuration configurationOf(const ob::State* state) {
  const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  Configuration q{};
  for (int i = 0; i < kDof; ++i) q[static_cast<size_t>(i)] = v[i];
  return q;
}

void setState(const Configuration& q, ob::State* state) {
  double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < kDof; ++i) v[i] = q[static_cast<size_t>(i)];
}

ob::SpaceInformationPtr makeSecondarySpace(const ConfigurationValidator& validator, double resolution) {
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

}  // namespace sp
