#include "stages/parse/outline_check.h"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>
#include <cmath>
#include <regex>
#include <sstream>

#include "pipeline/input_limits.h"

namespace sp {

namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using CcwRing = bg::model::ring<BgPoint, /*clockwise=*/false, /*closed=*/false>;
using CwRing = bg::model::ring<BgPoint, /*clockwise=*/true, /*closed=*/false>;

std::string pointText(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

double signedDoubleArea(const std::vector<Eigen::Vector2d>& points) {
  double area = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& a = points[i];
    const auto& b = points[(i + 1) % points.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

// True when every point lies on the line through the two points farthest apart along x or y
// (within a relative tolerance of the outline's size).
bool allOnOneLine(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  double size = (hi - lo).maxCoeff();
  if (size == 0) return true;
  int axis = (hi - lo).x() >= (hi - lo).y() ? 0 : 1;
  auto [a, b] = std::minmax_element(points.begin(), points.end(),
                                    [axis](const auto& p, const auto& q) { return p[axis] < q[axis]; });
  Eigen::Vector2d dir = (*b - *a).normalized();
  for (const auto& p : points) {
    Eigen::Vector2d d = p - *a;
    if (std::abs(dir.x() * d.y() - dir.y() * d.x()) > 1e-9 * size) return false;
  }
  return true;
}

// "crosses itself: edge 0-1 meets edge 2-3 at (0.5, 0.5)" from Boost.Geometry's validity message.
std::string describeSelfIntersection(const std::string& message, size_t count) {
  std::smatch at, ids;
  std::string where;
  if (std::regex_search(message, at, std::regex(R"(found at \(([^)]*)\))"))) where = " at (" + at[1].str() + ")";
  if (std::regex_search(message, ids, std::regex(R"(\{-?\d+, -?\d+, -?\d+, (\d+)\}/\{-?\d+, -?\d+, -?\d+, (\d+)\})"))) {
    size_t e1 = std::stoul(ids[1].str()), e2 = std::stoul(ids[2].str());
    auto edge = [count](size_t e) { return std::to_string(e) + "-" + std::to_string((e + 1) % count); };
    return "crosses itself: edge " + edge(e1) + " meets edge " + edge(e2) + where;
  }
  return "crosses itself" + where;
}

// Empty when no edge crosses or touches another; else where (points already checked for
// repeats and a line).
template <typename Ring>
std::string crossingProblem(const std::vector<Eigen::Vector2d>& points) {
  Ring ring;
  ring.reserve(points.size());
  for (const auto& p : points) ring.push_back(BgPoint(p.x(), p.y()));
  // intersects() is the quick test; is_valid() then says where, for the message.
  if (!bg::intersects(ring)) return "";
  std::string message;
  bg::validity_failure_type failure = bg::no_failure;
  bg::is_valid(ring, failure);
  bg::is_valid(ring, message);
  if (failure == bg::failure_spikes) {
    std::smatch at;
    std::string where;
    if (std::regex_search(message, at, std::regex(R"(apex at \(([^)]*)\))"))) where = " at (" + at[1].str() + ")";
    return "folds back on itself" + where + " (an edge runs back along the one before it)";
  }
  return describeSelfIntersection(message, points.size());
}

}  // namespace

std::string outlineProblem(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3) return "has " + std::to_string(points.size()) + " points; an outline needs at least three";
  if (points.size() > kMaxOutlinePoints)
    return "has " + std::to_string(points.size()) + " points; the limit is " + std::to_string(kMaxOutlinePoints);
  for (size_t i = 0; i < points.size(); ++i) {
    size_t next = (i + 1) % points.size();
    if (points[i] == points[next]) {
      if (next == 0) return "repeats its first point " + pointText(points[0]) + " at the end (point " + std::to_string(i) +
                            "); an outline closes by itself, leave the last point out";
      return "repeats a point: points " + std::to_string(i) + " and " + std::to_string(next) + " are both " +
             pointText(points[i]);
    }
  }
  if (allOnOneLine(points)) return "has no area (its points are on a line)";
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& before = points[(i + points.size() - 1) % points.size()];
    const Eigen::Vector2d& after = points[(i + 1) % points.size()];
    Eigen::Vector2d in = points[i] - before, out = after - points[i];
    double cross = in.x() * out.y() - in.y() * out.x();
    if (in.dot(out) < 0 && std::abs(cross) <= 1e-12 * in.norm() * out.norm())
      return "folds back on itself at point " + std::to_string(i) + " " + pointText(points[i]) +
             ": the edges on either side of it run along each other";
  }
  // The ring type follows the outline's own winding, so that Boost.Geometry's edge numbers
  // are the file's.
  return signedDoubleArea(points) >= 0 ? crossingProblem<CcwRing>(points) : crossingProblem<CwRing>(points);
}

}  // namespace sp
