// The configuration space the secondary stage hands to OMPL (path simplification, local repair):
// the 12 DOF inside configurationBounds, validity by our validator, motions checked by OMPL's
// DiscreteMotionValidator at the poses our motion check tests.
#pragma once

#include <cstdint>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/State.h>
#include <ompl/geometric/PathSimplifier.h>

#include "motion/configuration_validator.h"

namespace sp {

// The space information; `resolution` is the finest configuration-space distance between the
// poses checked along a motion.
ompl::base::SpaceInformationPtr makeSecondarySpace(const ConfigurationValidator& validator, double resolution);

// A state's values as a configuration, and back.
Configuration configurationOf(const ompl::base::State* state);
void setState(const Configuration& q, ompl::base::State* state);

// OMPL's simplifier with its random number generator seeded explicitly.
class SeededSimplifier : public ompl::geometric::PathSimplifier {
 public:
  SeededSimplifier(const ompl::base::SpaceInformationPtr& si, std::uint32_t seed)
      : ompl::geometric::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace sp
