// Checks of timed poses: every pose valid, and the motion between consecutive poses valid at
// sub-frame steps (not only at the frames).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motion/configuration_validator.h"
#include "stages/secondary/pose_interpolation.h"

namespace sp {

// Finest configuration-space distance between two checked poses of a motion.
inline constexpr double kMotionResolution = 0.004;

// A pose or motion that is not allowed.
struct MotionFault {
  size_t frame = 0;    // the pose, or the end of the motion, that fails
  double fraction = 0; // where on the motion from frame - 1 (1 = at the frame itself)
  std::string why;
};

// How many steps the motion check divides the motion from a to b into: it tests the poses
// interpolate(a, b, k / steps) for 0 < k < steps.
int motionCheckSteps(const PoseInterpolator& interpolator, const Configuration& a, const Configuration& b,
                     double resolution = kMotionResolution);

// True when every pose strictly between a and b, at most `resolution` apart, is valid (the end
// poses are not checked).
bool motionInteriorValid(const ConfigurationValidator& validator, const PoseInterpolator& interpolator,
                         const Configuration& a, const Configuration& b, double resolution = kMotionResolution);

// The first invalid pose or inter-frame motion of a sequence; nothing when all are valid.
std::optional<MotionFault> firstMotionFault(const ConfigurationValidator& validator,
                                            const PoseInterpolator& interpolator,
                                            const std::vector<Configuration>& poses,
                                            double resolution = kMotionResolution);

// The same with a validator per pose (the facing of each frame): the motion from pose i - 1 to
// pose i is checked with pose i - 1's, a pose with its own and, where the validator changes (the
// puppet turns), with the one before as well.
std::optional<MotionFault> firstMotionFault(const std::vector<const ConfigurationValidator*>& validators,
                                            const PoseInterpolator& interpolator,
                                            const std::vector<Configuration>& poses,
                                            double resolution = kMotionResolution);

}  // namespace sp
