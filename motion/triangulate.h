// Ear-clipping triangulation of simple polygons (concave allowed), for the collision world.
#pragma once

#include <array>
#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

using Triangle2 = std::array<Eigen::Vector2d, 3>;

// Splits a simple polygon (either winding, no self-intersections) into counter-clockwise
// triangles that cover it exactly. Repeated and collinear vertices are dropped.
std::vector<Triangle2> triangulatePolygon(const Polygon& polygon);

// Twice the signed area of a polygon (positive when counter-clockwise).
double signedDoubleArea(const Polygon& polygon);

}  // namespace sp
