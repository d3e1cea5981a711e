#include "motion/configuration_bounds.h"

namespace sp {

namespace ob = ompl::base;

ob::RealVectorBounds configurationBounds(const ConfigurationValidator& validator) {
  ob::RealVectorBounds bounds(kDof);
  bounds.setLow(0, 0);
  bounds.setHigh(0, validator.screen().x());
  bounds.setLow(1, 0);
  bounds.setHigh(1, validator.screen().y());
  for (auto& joint : validator.world().kinematics().puppet().joints) {
    auto i = static_cast<unsigned>(configIndexOfJoint(joint.id));
    bounds.setLow(i, joint.minAngle);
    bounds.setHigh(i, joint.maxAngle);
  }
  return bounds;
}

}  // namespace sp
