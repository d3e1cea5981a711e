#include "stages/secondary/frame_retiming.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "stages/secondary/corner_snapping.h"
#include "stages/secondary/motion_check.h"

namespace sp {

std::optional<std::vector<Configuration>> checkedPosesAlong(const std::vector<Configuration>& path,
                                                            const ConfigurationValidator& validator,
                                                            const PoseInterpolator& interpolator, double resolution) {
  if (path.empty()) return std::vector<Configuration>{};
  if (!validator.valid(path.front())) return std::nullopt;
  std::vector<Configuration> out{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const int steps = motionCheckSteps(interpolator, path[i - 1], path[i], resolution);
    for (int k = 1; k < steps; ++k) {
      Configuration q = interpolator.interpolate(path[i - 1], path[i], static_cast<double>(k) / steps);
      if (!validator.valid(q)) return std::nullopt;
      out.push_back(q);
    }
    if (!validator.valid(path[i])) return std::nullopt;
    out.push_back(path[i]);
  }
  return out;
}

namespace {

// The path's measure with a weight per segment: a frame's share of the phase's (eased) progress
// is its share of the weighted measure, so a segment of weight 2 takes twice the time it did.
class WeightedMeasure {
 public:
  explicit WeightedMeasure(const ArcLengthPath& path)
      : corners_(path.vertexMeasures()), weights_(corners_.size() > 1 ? corners_.size() - 1 : 0, 1.0) {}

  // Measures along the path for the unweighted `measures` (0 and length() stay exactly).
  std::vector<double> place(const std::vector<double>& measures) const {
    const double length = corners_.back();
    std::vector<double> weighted{0.0};
    for (size_t j = 0; j < weights_.size(); ++j)
      weighted.push_back(weighted.back() + weights_[j] * (corners_[j + 1] - corners_[j]));
    std::vector<double> out;
    for (double s : measures) {
      if (s <= 0 || length <= 0) {
        out.push_back(0);
        continue;
      }
      if (s >= length) {
        out.push_back(length);
        continue;
      }
      const double target = s / length * weighted.back();
      auto it = std::upper_bound(weighted.begin(), weighted.end(), target);
      size_t j = static_cast<size_t>(it - weighted.begin());  // weighted[j - 1] <= target < weighted[j]
      if (j == 0 || j >= weighted.size()) {
        out.push_back(j == 0 ? 0.0 : length);
        continue;
      }
      out.push_back(std::min(length, corners_[j - 1] + (target - weighted[j - 1]) / weights_[j - 1]));
    }
    return out;
  }

  // Up to doubles the weight of the segments between measures a and b, tapering (a raised
  // cosine) to nothing over b - a either side, so the speed changes smoothly.
  void slowDown(double a, double b) {
    const double taper = std::max(b - a, 1e-6);
    for (size_t j = 0; j < weights_.size(); ++j) {
      const double mid = 0.5 * (corners_[j] + corners_[j + 1]);
      const double d = mid < a ? a - mid : (mid > b ? mid - b : 0.0);
      if (d < taper) weights_[j] *= 1.0 + 0.5 * (1.0 + std::cos(M_PI * d / taper));
    }
  }

  // The measure of the vertex nearest to s.
  double nearestCorner(double s) const {
    auto it = std::lower_bound(corners_.begin(), corners_.end(), s);
    if (it == corners_.end()) return corners_.back();
    if (it == corners_.begin()) return *it;
    return s - *(it - 1) <= *it - s ? *(it - 1) : *it;
  }

 private:
  const std::vector<double>& corners_;
  std::vector<double> weights_;
};

}  // namespace

std::optional<std::vector<double>> retimeFrames(const ArcLengthPath& path, const ConfigurationValidator& validator,
                                                const PoseInterpolator& interpolator,
                                                const std::vector<double>& measures, int maxRounds) {
  const double length = path.length();
  WeightedMeasure weighted(path);
  for (int round = 0; round <= maxRounds; ++round) {
    std::vector<double> placed = round == 0 ? measures : weighted.place(measures);
    // A frame between two vertices is a pose nobody checked: an invalid one moves onto the
    // nearest vertex (all of them valid).
    for (size_t i = 0; i < placed.size(); ++i)
      if (placed[i] > 0 && placed[i] < length && !validator.valid(path.at(placed[i])))
        placed[i] = weighted.nearestCorner(placed[i]);
    for (size_t i = 1; i < placed.size(); ++i) placed[i] = std::max(placed[i], placed[i - 1]);
    snapFramesToCorners(path, validator, interpolator, placed);  // what it cannot fix is slowed down below

    std::vector<std::pair<double, double>> bad;
    Configuration previous = path.at(placed.front());
    for (size_t i = 1; i < placed.size(); ++i) {
      const Configuration pose = path.at(placed[i]);
      if (!validator.valid(pose) || !motionInteriorValid(validator, interpolator, previous, pose))
        bad.emplace_back(placed[i - 1], placed[i]);
      previous = pose;
    }
    if (bad.empty()) return placed;
    for (auto& [a, b] : bad) weighted.slowDown(a, b);
  }
  return std::nullopt;
}

}  // namespace sp
