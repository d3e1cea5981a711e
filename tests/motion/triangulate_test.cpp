// The CGAL triangulation of outlines: exact cover (area, and every sample point inside the
// outline inside exactly one triangle), holes by the even-odd rule, degenerate input.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/triangulate.h"

namespace sp {
namespace {

Polygon square(double cx, double cy, double h) {
  return {{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}};
}

double coveredArea(const std::vector<Triangle2>& triangles) {
  double area = 0;
  for (auto& t : triangles) area += 0.5 * signedDoubleArea({t[0], t[1], t[2]});
  return area;
}

// Even-odd point-in-polygon over several rings.
bool insideRings(const std::vector<Polygon>& rings, const Eigen::Vector2d& p) {
  bool inside = false;
  for (auto& ring : rings)
    for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const auto& a = ring[i];
      const auto& b = ring[j];
      if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
        inside = !inside;
    }
  return inside;
}

bool insideTriangle(const Triangle2& t, const Eigen::Vector2d& p) {
  for (int e = 0; e < 3; ++e) {
    const auto& a = t[static_cast<size_t>(e)];
    const auto& b = t[static_cast<size_t>((e + 1) % 3)];
    if ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x() < 0) return false;
  }
  return true;
}

// Every triangle counter-clockwise with area, the area that of the rings, and each point of a
// grid over the rings' bounds (off their edges by construction) in exactly as many triangles
// as the rings say (one inside, none outside).
void expectExactCover(const std::vector<Polygon>& rings, const std::vector<Triangle2>& triangles, double area) {
  for (auto& t : triangles) EXPECT_GT(signedDoubleArea({t[0], t[1], t[2]}), 0);
  EXPECT_NEAR(coveredArea(triangles), area, 1e-9 * std::max(1.0, std::abs(area)));
  Eigen::Vector2d lo = rings[0][0], hi = lo;
  for (auto& ring : rings)
    for (auto& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int steps = 23;
  int wrong = 0;
  for (int i = 0; i < steps; ++i)
    for (int j = 0; j < steps; ++j) {
      // Irrational offsets keep the samples off the (rational) edges and vertices.
      const Eigen::Vector2d p(lo.x() + (hi.x() - lo.x()) * (i + 0.5 + 0.0137 * M_SQRT2) / steps,
                              lo.y() + (hi.y() - lo.y()) * (j + 0.5 + 0.0071 * M_PI) / steps);
      int count = 0;
      for (auto& t : triangles) count += insideTriangle(t, p);
      if (count != (insideRings(rings, p) ? 1 : 0)) ++wrong;
    }
  EXPECT_EQ(wrong, 0) << "sample points covered the wrong number of times";
}

TEST(Triangulate, ConcaveOutlineOfManyPointsIsCoveredExactly) {
  // A scalloped rim, 3,000 points: concave at every scallop.
  Polygon rim;
  for (int i = 0; i < 3000; ++i) {
    const double a = 2 * M_PI * i / 3000;
    const double r = 1 + 0.3 * std::sin(41 * a) + 0.05 * std::sin(400 * a);
    rim.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  auto triangles = triangulatePolygon(rim);
  EXPECT_EQ(triangles.size(), rim.size() - 2);  // no points added
  expectExactCover({rim}, triangles, 0.5 * signedDoubleArea(rim));
  // Clockwise: the same cover.
  Polygon clockwise(rim.rbegin(), rim.rend());
  auto reversed = triangulatePolygon(clockwise);
  EXPECT_EQ(reversed.size(), rim.size() - 2);
  expectExactCover({clockwise}, reversed, 0.5 * signedDoubleArea(rim));
}

TEST(Triangulate, RingInsideARingIsAHoleAndARingInsideTheHoleAnIsland) {
  const Polygon outer = square(0, 0, 1);  // area 4
  Polygon hole = square(0, 0, 0.5);       // area 1, given clockwise: winding does not matter
  hole = Polygon(hole.rbegin(), hole.rend());
  const Polygon island = square(0, 0, 0.2);  // area 0.16
  auto ring = triangulateRegion({outer, hole});
  expectExactCover({outer, hole}, ring, 3.0);
  for (auto& t : ring) EXPECT_FALSE(insideTriangle(t, {0, 0}));
  auto withIsland = triangulateRegion({outer, hole, island});
  expectExactCover({outer, hole, island}, withIsland, 3.16);
  // Two separate outlines are two pieces.
  expectExactCover({square(-2, 0, 0.5), square(2, 0, 0.5)}, triangulateRegion({square(-2, 0, 0.5), square(2, 0, 0.5)}),
                   2.0);
}

TEST(Triangulate, DegenerateInputGivesNoTrianglesOrTheAreaThatIsThere) {
  EXPECT_TRUE(triangulatePolygon({}).empty());
  EXPECT_TRUE(triangulatePolygon({{0, 0}, {1, 1}}).empty());
  EXPECT_TRUE(triangulatePolygon({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).empty());  // on one line
  EXPECT_TRUE(triangulatePolygon({{1, 1}, {1, 1}, {1, 1}}).empty());          // one point
  EXPECT_TRUE(triangulateRegion({}).empty());
  // Repeated points, a closing repeat and points along an edge change nothing but the count.
  const Polygon repeats{{0, 0}, {0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 1}, {0, 1}, {0, 0}};
  auto triangles = triangulatePolygon(repeats);
  expectExactCover({repeats}, triangles, 2.0);
  // A bow tie (crosses itself at (1, 0.5)): split at the crossing, both lobes covered.
  const Polygon bowTie{{0, 0}, {2, 1}, {2, 0}, {0, 1}};
  expectExactCover({bowTie}, triangulatePolygon(bowTie), 1.0);
  // Two squares touching at a corner, as one outline.
  const Polygon touching{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}};
  expectExactCover({touching}, triangulatePolygon(touching), 2.0);
}

}  // namespace
}  // namespace sp
