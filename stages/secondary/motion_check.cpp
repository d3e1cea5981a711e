#include "stages/secondary/motion_check.h"

#include <cmath>

namespace sp {

int motionCheckSteps(const PoseInterpolator& interpolator, const Configuration& a, const Configuration& b,
                     double resolution) {
  return std::max(1, static_cast<int>(std::ceil(interpolator.distance(a, b) / resolution)));
}

bool motionInteriorValid(const ConfigurationValidator& validator, const PoseInterpolator& interpolator,
                         const Configuration& a, const Configuration& b, double resolution) {
  const int steps = motionCheckSteps(interpolator, a, b, resolution);
  for (int k = 1; k < steps; ++k)
    if (!validator.valid(interpolator.interpolate(a, b, static_cast<double>(k) / steps))) return false;
  return true;
}

std::optional<MotionFault> firstMotionFault(const ConfigurationValidator& validator,
                                            const PoseInterpolator& interpolator,
                                            const std::vector<Configuration>& poses, double resolution) {
  return firstMotionFault(std::vector<const ConfigurationValidator*>(poses.size(), &validator), interpolator, poses,
                          resolution);
}

std::optional<MotionFault> firstMotionFault(const std::vector<const ConfigurationValidator*>& validators,
                                            const PoseInterpolator& interpolator,
                                            const std::vector<Configuration>& poses, double resolution) {
  for (size_t i = 0; i < poses.size(); ++i) {
    if (i > 0) {
      const ConfigurationValidator& validator = *validators[i - 1];
      const int steps = motionCheckSteps(interpolator, poses[i - 1], poses[i], resolution);
      for (int k = 1; k < steps; ++k) {
        const double s = static_cast<double>(k) / steps;
        std::string why = validator.explain(interpolator.interpolate(poses[i - 1], poses[i], s));
        if (!why.empty()) return MotionFault{i, s, why};
      }
    }
    std::string why = validators[i]->explain(poses[i]);
    if (why.empty() && i > 0 && validators[i - 1] != validators[i])
      if (std::string turned = validators[i - 1]->explain(poses[i]); !turned.empty()) why = "at the turn: " + turned;
    if (!why.empty()) return MotionFault{i, 1.0, why};
  }
  return std::nullopt;
}

}  // namespace sp
