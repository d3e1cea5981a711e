#include "stages/legs/ground_surface.h"

#include <algorithm>
#include <cmath>

namespace sp {

GroundSurface::GroundSurface(const NamedPolygons& obstacles) {
  for (const auto& [name, polygon] : obstacles)
    for (size_t i = 0; i < polygon.size(); ++i) edges_.push_back({polygon[i], polygon[(i + 1) % polygon.size()]});
}

std::optional<double> GroundSurface::heightBelow(double x, double below) const {
  std::optional<double> best;
  for (const Edge& e : edges_) {
    const double x0 = std::min(e.a.x(), e.b.x()), x1 = std::max(e.a.x(), e.b.x());
    if (x < x0 || x > x1) continue;
    double y;
    if (x1 - x0 < 1e-12) {
      y = std::max(e.a.y(), e.b.y());  // a vertical edge (a riser): its top
    } else {
      const double u = (x - e.a.x()) / (e.b.x() - e.a.x());
      y = e.a.y() + u * (e.b.y() - e.a.y());
    }
    if (y <= below && (!best || y > *best)) best = y;
  }
  return best;
}

double GroundSurface::heightOr(double x, double below, double fallback) const {
  return heightBelow(x, below).value_or(fallback);
}

std::vector<std::pair<double, double>> GroundSurface::spanHeights(double x, double halfWidth, double below) const {
  const int samples = 9;
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i < samples; ++i) {
    const double xi = x - halfWidth + 2 * halfWidth * i / (samples - 1);
    if (auto h = heightBelow(xi, below)) points.push_back({xi, *h});
  }
  return points;
}

double GroundSurface::meanHeight(double x, double halfWidth, double below, double fallback) const {
  const auto points = spanHeights(x, halfWidth, below);
  double sum = 0;
  for (const auto& point : points) sum += point.second;
  return points.empty() ? fallback : sum / static_cast<double>(points.size());
}

double GroundSurface::lowestHeight(double x, double halfWidth, double below, double fallback) const {
  const auto points = spanHeights(x, halfWidth, below);
  std::optional<double> lowest;
  for (const auto& point : points) lowest = lowest ? std::min(*lowest, point.second) : point.second;
  return lowest.value_or(fallback);
}

double GroundSurface::chordDeviation(double x, double halfWidth, double below) const {
  const auto points = spanHeights(x, halfWidth, below);
  if (points.size() < 3) return 0;
  const auto [x0, y0] = points.front();
  const auto [x1, y1] = points.back();
  double deviation = 0;
  for (const auto& [xi, yi] : points)
    deviation = std::max(deviation, std::abs(yi - (y0 + (y1 - y0) * (xi - x0) / (x1 - x0))));
  return deviation;
}

}  // namespace sp
