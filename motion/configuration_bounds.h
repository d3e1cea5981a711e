// Bounds of the 12-DOF configuration space as OMPL takes them: the pelvis on the screen, every
// angle inside its joint's limits (angles do not wrap). Shared by the planners and the
// secondary stage's smoothing.
#pragma once

#include <ompl/base/spaces/RealVectorBounds.h>

#include "motion/configuration_validator.h"

namespace sp {

// The bounds for `validator`'s puppet on its screen.
ompl::base::RealVectorBounds configurationBounds(const ConfigurationValidator& validator);

}  // namespace sp
