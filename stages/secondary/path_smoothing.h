// Smoothing of a phase's planner path with OMPL's path simplification: vertex reduction and
// shortcutting (the zigzag of the random tree goes), then B-spline smoothing (corners round
// off). Every change OMPL makes is checked by its motion validator against our validity checker.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "motion/configuration_validator.h"

namespace sp {

// How much of the simplification to apply; the secondary stage tries them in this order.
enum class SmoothingLevel { kShortcutAndSpline, kShortcut, kNone };

// "shortcut+bspline", "shortcut", "none".
std::string smoothingLevelName(SmoothingLevel level);

// The smoothed path; its first and last poses are those of `path`, exactly. `seed` drives the
// shortcut sampling, so the same inputs give the same path. `resolution` is the finest
// configuration-space distance between the poses OMPL checks along a motion.
std::vector<Configuration> smoothPath(const std::vector<Configuration>& path, const ConfigurationValidator& validator,
                                      SmoothingLevel level, std::uint32_t seed, double resolution);

}  // namespace sp
