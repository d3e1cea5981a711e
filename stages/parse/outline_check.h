// Checks a hand-written outline (a polygon) and says what is wrong with it, in words.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sp {

// Empty when `points` is a usable outline: 3 to kMaxOutlinePoints points, no point repeated
// right after itself, not all on one line, no spike (an edge running back along the one before
// it), and no edge crossing or touching another. Otherwise the problem, naming the points
// ("repeats a point: points 3 and 4 are both (1, 2)", "crosses itself: edge 1-2 meets edge 4-5
// at (0.5, 0.5)"); points are numbered from 0, as in the file.
// Either winding is usable (the triangulation orients each outline itself).
std::string outlineProblem(const std::vector<Eigen::Vector2d>& points);

}  // namespace sp
