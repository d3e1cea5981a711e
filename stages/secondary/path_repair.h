// Local repair of a planner path (issue 13): the planner checks a motion at states no point of
// the puppet moves more than a centimetre between, the secondary stage every 0.004 of
// configuration-space distance; where the finer check finds a touch between two of the planner's
// checked states, that stretch of the segment is replaced by a short detour between the valid
// poses either side of it, planned by OMPL's RRTConnect with the finer check.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "motion/configuration_validator.h"
#include "stages/secondary/pose_interpolation.h"

namespace sp {

// The path with every stretch that the motion check at `resolution` finds invalid replaced by a
// detour; the path itself when it is valid; nothing when a detour is not found within
// `iterations` per stretch, or a vertex is invalid. Deterministic: `seed` drives the detours.
std::optional<std::vector<Configuration>> repairPath(const std::vector<Configuration>& path,
                                                     const ConfigurationValidator& validator,
                                                     const PoseInterpolator& interpolator, std::uint32_t seed,
                                                     double resolution, long iterations = 5000);

}  // namespace sp
