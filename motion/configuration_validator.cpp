#include "motion/configuration_validator.h"

#include <cmath>
#include <sstream>

namespace sp {

bool ConfigurationValidator::withinLimits(const Configuration& q) const {
  if (q[0] < 0 || q[0] > screen_.x() || q[1] < 0 || q[1] > screen_.y()) return false;
  const double slack = 1e-9;
  for (auto& joint : world_.kinematics().puppet().joints) {
    double angle = q[static_cast<size_t>(configIndexOfJoint(joint.id))];
    if (angle < joint.minAngle - slack || angle > joint.maxAngle + slack) return false;
  }
  return true;
}

bool ConfigurationValidator::valid(const Configuration& q) const { return withinLimits(q) && !world_.touches(q); }

std::string ConfigurationValidator::explain(const Configuration& q) const {
  if (q[0] < 0 || q[0] > screen_.x() || q[1] < 0 || q[1] > screen_.y()) {
    std::ostringstream s;
    s << "the pelvis (" << q[0] << ", " << q[1] << ") is outside the screen";
    return s.str();
  }
  const double slack = 1e-9;
  for (auto& joint : world_.kinematics().puppet().joints) {
    double angle = q[static_cast<size_t>(configIndexOfJoint(joint.id))];
    if (angle < joint.minAngle - slack || angle > joint.maxAngle + slack) {
      std::ostringstream s;
      s << "joint " << joint.id << " (" << joint.name << ") at " << angle * 180 / M_PI
        << " deg is outside its limits";
      return s.str();
    }
  }
  if (auto contact = world_.firstContact(q))
    return "part '" + contact->partName + "' touches '" + contact->obstacleName + "'";
  return "";
}

}  // namespace sp
