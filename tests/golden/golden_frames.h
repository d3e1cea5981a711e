// Golden frames: which frames of a scene are kept as goldens, and the page a failure leaves
// (expected, actual and diff side by side).
#pragma once

#include <string>
#include <vector>

#include "cli/image_compare.h"
#include "pipeline/file_system.h"
#include "pipeline/scene_model.h"

namespace sp::golden {

// Frame indices (0-based) at every key frame time of every actor and half-way through each
// phase, sorted, without repeats, below `frameCount`.
std::vector<long> goldenFrameIndices(const Scene& scene, long frameCount);

// One frame that is outside tolerance (or has no golden).
struct FrameFailure {
  std::string frame;     // "00001.png"
  ImageDiff diff;
  std::string problem;   // empty for a plain tolerance miss
};

// Writes <dir>/index.html showing <name>-expected.png, -actual.png and -diff.png of every
// failure (the images must already be in <dir>); returns the page's path.
StatusOr<std::string> writeFailurePage(FileSystem& fs, const std::string& dir, const std::string& scene,
                                       const std::vector<FrameFailure>& failures, const CompareTolerance& tolerance);

}  // namespace sp::golden
