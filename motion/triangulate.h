// Triangulation of outlines for the collision world: CGAL's constrained Delaunay triangulation
// (O(n log n)), the faces inside the outlines kept.
#pragma once

#include <array>
#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

using Triangle2 = std::array<Eigen::Vector2d, 3>;

// Splits a polygon (either winding, concave allowed) into counter-clockwise triangles that
// cover it exactly, using only its own points. Repeated points are merged; fewer than three
// distinct points or points on one line give no triangles. A polygon that crosses itself is
// split at its crossings and covered where an odd number of its loops wind around.
std::vector<Triangle2> triangulatePolygon(const Polygon& polygon);

// Triangulates the region bounded by several rings (either winding each) under the even-odd
// rule: a ring inside another is a hole in it, a ring inside a hole is an island, and so on.
// Rings may touch at points; their edges may not overlap.
std::vector<Triangle2> triangulateRegion(const std::vector<Polygon>& rings);

// Twice the signed area of a polygon (positive when counter-clockwise).
double signedDoubleArea(const Polygon& polygon);

}  // namespace sp
