// The walkable surface of an actor's layer: where a vertical line at x meets the top of the
// same-layer obstacles (ground, a bridge deck, terrain, a stair tread).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "stages/legs/leg_search.h"

namespace sp {

// Answers "how high is the surface under x, below a height" over the obstacles' outlines.
class GroundSurface {
 public:
  explicit GroundSurface(const NamedPolygons& obstacles);

  // The highest point at x where an outline's boundary is crossed going down from `below`
  // (inclusive), i.e. the top of the first obstacle under that height; nothing when there is none.
  std::optional<double> heightBelow(double x, double below) const;
  // heightBelow, or `fallback` when nothing is under x.
  double heightOr(double x, double below, double fallback) const;
  // The mean surface height over [x - halfWidth, x + halfWidth] (samples), nothing-under-x
  // samples left out; `fallback` when all are.
  double meanHeight(double x, double halfWidth, double below, double fallback) const;
  // The lowest surface height over the same samples; `fallback` when none has a surface.
  double lowestHeight(double x, double halfWidth, double below, double fallback) const;
  // How far the surface departs from a straight line over the same samples: the largest distance,
  // in height, of a sample from the chord through the first and the last sample that have a
  // surface (0 on a straight slope or level ground, about a riser's height across a step).
  double chordDeviation(double x, double halfWidth, double below) const;
  bool empty() const { return edges_.empty(); }

 private:
  struct Edge {
    Eigen::Vector2d a, b;
  };
  // The samples the span answers above share: (x, height) at 9 evenly spaced points of
  // [x - halfWidth, x + halfWidth] that have a surface under `below`.
  std::vector<std::pair<double, double>> spanHeights(double x, double halfWidth, double below) const;
  std::vector<Edge> edges_;
};

}  // namespace sp
