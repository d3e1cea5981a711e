// Local retiming of a phase (issue 13): a valid path sampled at the frames can still be invalid
// between frames, where the straight motion from one frame to the next cuts across several of
// the path's corners (the planner's zigzag through a tight spot, a duck under a lintel). There the
// frames get more of the phase's time: the path's measure is weighted up around each bad motion
// (a smooth bump, so the puppet slows down and speeds up again without a jolt) and the frames are
// placed again, until every motion between frames is valid. The path and the key frames' times
// stay; only where along the path each frame is changes.
#pragma once

#include <optional>
#include <vector>

#include "motion/configuration_validator.h"
#include "stages/secondary/path_timing.h"

namespace sp {

// The path with the poses that the motion check tests along each segment inserted as vertices
// (every one of them valid, so consecutive vertices are at most `resolution` apart and the motion
// between them needs no check); nothing when a vertex or one of those poses is invalid.
std::optional<std::vector<Configuration>> checkedPosesAlong(const std::vector<Configuration>& path,
                                                            const ConfigurationValidator& validator,
                                                            const PoseInterpolator& interpolator, double resolution);

// Places the frames at measures along `path` (every vertex valid, consecutive vertices at most the
// motion check's resolution apart: checkedPosesAlong's). `measures` are the frames' eased measures
// (increasing; 0 and path.length() are key frames and stay there); the last may be the next key
// frame's (at length()). Returns measures with every frame pose and every motion between
// consecutive frames valid, at most `maxRounds` reweightings away; nothing when the frames are too
// few to follow the path. A phase whose frames are already valid is returned unchanged.
std::optional<std::vector<double>> retimeFrames(const ArcLengthPath& path, const ConfigurationValidator& validator,
                                                const PoseInterpolator& interpolator,
                                                const std::vector<double>& measures, int maxRounds = 48);

}  // namespace sp
