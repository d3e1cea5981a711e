#include "motion/triangulate.h"

#include <cmath>

namespace sp {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// True when p lies inside or on the counter-clockwise triangle abc.
bool insideTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::Vector2d& c) {
  const double eps = 1e-12;
  return cross(a, b, p) >= -eps && cross(b, c, p) >= -eps && cross(c, a, p) >= -eps;
}

// Removes repeated points and the closing duplicate.
Polygon cleaned(const Polygon& polygon) {
  Polygon out;
  for (auto& p : polygon)
    if (out.empty() || (p - out.back()).norm() > 1e-12) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= 1e-12) out.pop_back();
  return out;
}

}  // namespace

double signedDoubleArea(const Polygon& polygon) {
  double area = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

std::vector<Triangle2> triangulatePolygon(const Polygon& polygon) {
  Polygon ring = cleaned(polygon);
  std::vector<Triangle2> triangles;
  if (ring.size() < 3) return triangles;
  if (signedDoubleArea(ring) < 0) ring = Polygon(ring.rbegin(), ring.rend());
  const double collinear = 1e-14;
  while (ring.size() > 3) {
    const size_t n = ring.size();
    bool clipped = false;
    for (size_t i = 0; i < n && !clipped; ++i) {
      const auto& a = ring[(i + n - 1) % n];
      const auto& b = ring[i];
      const auto& c = ring[(i + 1) % n];
      double turn = cross(a, b, c);
      if (std::fabs(turn) <= collinear) {  // a straight vertex: drop it, it adds no area
        ring.erase(ring.begin() + static_cast<long>(i));
        clipped = true;
        break;
      }
      if (turn < 0) continue;  // reflex vertex: not an ear
      bool blocked = false;
      for (size_t k = 0; k < n && !blocked; ++k) {
        if (k == i || k == (i + n - 1) % n || k == (i + 1) % n) continue;
        if ((ring[k] - a).norm() < 1e-12 || (ring[k] - b).norm() < 1e-12 || (ring[k] - c).norm() < 1e-12) continue;
        blocked = insideTriangle(ring[k], a, b, c);
      }
      if (blocked) continue;
      triangles.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<long>(i));
      clipped = true;
    }
    if (!clipped) {  // not a simple polygon: cover the rest with a fan rather than loop forever
      for (size_t i = 1; i + 1 < ring.size(); ++i) triangles.push_back({ring[0], ring[i], ring[i + 1]});
      return triangles;
    }
  }
  if (std::fabs(cross(ring[0], ring[1], ring[2])) > collinear) triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

}  // namespace sp
