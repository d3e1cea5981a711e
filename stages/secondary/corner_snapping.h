// Frames on a valid piecewise-linear path can still cut its corners: the straight motion between
// two frames that straddle a vertex leaves the path, and near an obstacle (a shortcut hugs it)
// that motion can touch. The fix moves one of the two frames onto the corner vertex (a shift of
// less than one frame's progress), so each motion between frames runs along one segment.
#pragma once

#include <vector>

#include "motion/configuration_validator.h"
#include "stages/secondary/path_timing.h"

namespace sp {

// Adjusts the frames' measures along `path` (increasing; those at 0 or length() are key frames
// and stay) until every motion between consecutive frames is valid. Returns false when a bad
// motion cannot be fixed that way (no single corner between its frames).
bool snapFramesToCorners(const ArcLengthPath& path, const ConfigurationValidator& validator,
                         const PoseInterpolator& interpolator, std::vector<double>& measures);

}  // namespace sp
