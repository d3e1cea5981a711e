#include "stages/secondary/corner_snapping.h"

#include <algorithm>
#include <cmath>

#include "stages/secondary/motion_check.h"

namespace sp {

bool snapFramesToCorners(const ArcLengthPath& path, const ConfigurationValidator& validator,
                         const PoseInterpolator& interpolator, std::vector<double>& measures) {
  const size_t n = measures.size();
  const std::vector<double>& corners = path.vertexMeasures();
  std::vector<bool> moved(n, false);
  std::vector<Configuration> poses;
  for (double s : measures) poses.push_back(path.at(s));
  size_t from = 1;
  for (size_t round = 0; round <= n; ++round) {
    size_t i = from;
    while (i < n && motionInteriorValid(validator, interpolator, poses[i - 1], poses[i])) ++i;
    if (i >= n) return true;
    // The corners strictly between the two frames.
    auto lo = std::upper_bound(corners.begin(), corners.end(), measures[i - 1]);
    auto hi = std::lower_bound(corners.begin(), corners.end(), measures[i]);
    if (hi - lo != 1) return false;
    const double corner = *lo;
    const auto fixedFrame = [&](size_t k) { return moved[k] || measures[k] <= 0 || measures[k] >= path.length(); };
    size_t pick = std::abs(measures[i] - corner) <= std::abs(corner - measures[i - 1]) ? i : i - 1;
    if (fixedFrame(pick)) pick = pick == i ? i - 1 : i;
    if (fixedFrame(pick)) return false;
    measures[pick] = corner;
    poses[pick] = path.at(corner);
    moved[pick] = true;
    from = std::max<size_t>(1, pick);  // re-check the motions on both sides of the moved frame
  }
  return false;
}

}  // namespace sp
