#include "motion/triangulate.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <cmath>
#include <deque>
#include <utility>

namespace sp {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// How many constrained edges lie between a face and the unbounded outside (-1: not reached).
struct FaceDepth {
  int nesting = -1;
};
using FaceBase = CGAL::Constrained_triangulation_face_base_2<
    Kernel, CGAL::Triangulation_face_base_with_info_2<FaceDepth, Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<Kernel>, FaceBase>;
// Exact predicates; where two outline edges cross, the crossing point is computed (inexactly) and
// inserted, so input that is not simple still triangulates instead of throwing.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, DataStructure, CGAL::Exact_predicates_tag>;

// Sets every face's nesting by a breadth-first walk from the infinite face: crossing a
// constrained edge goes one level deeper. Faces at odd depth are inside the outlines.
void markNesting(Cdt& cdt) {
  std::deque<std::pair<Cdt::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
  std::deque<std::pair<Cdt::Face_handle, int>> deeper;  // next level's seeds
  while (!queue.empty()) {
    while (!queue.empty()) {
      auto [face, depth] = queue.front();
      queue.pop_front();
      if (face->info().nesting != -1) continue;
      face->info().nesting = depth;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle next = face->neighbor(i);
        if (next->info().nesting != -1) continue;
        if (cdt.is_constrained({face, i}))
          deeper.emplace_back(next, depth + 1);
        else
          queue.emplace_back(next, depth);
      }
    }
    std::swap(queue, deeper);
  }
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

std::vector<Triangle2> triangulateRegion(const std::vector<Polygon>& rings) {
  std::vector<Kernel::Point_2> points;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (const Polygon& ring : rings) {
    if (ring.size() < 2) continue;
    const std::size_t first = points.size();
    for (auto& p : ring) points.emplace_back(p.x(), p.y());
    for (std::size_t i = 0; i < ring.size(); ++i)
      edges.emplace_back(first + i, first + (i + 1) % ring.size());
  }
  std::vector<Triangle2> triangles;
  if (points.size() < 3) return triangles;
  // Points first (spatially sorted by CGAL), then the edges between them: O(n log n).
  Cdt cdt;
  cdt.insert_constraints(points.begin(), points.end(), edges.begin(), edges.end());
  if (cdt.dimension() < 2) return triangles;  // all on one line (or one point)
  markNesting(cdt);
  triangles.reserve(static_cast<std::size_t>(cdt.number_of_faces()));
  for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face) {
    if (face->info().nesting % 2 != 1) continue;
    Triangle2 t;
    for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = {face->vertex(k)->point().x(), face->vertex(k)->point().y()};
    triangles.push_back(t);
  }
  return triangles;
}

std::vector<Triangle2> triangulatePolygon(const Polygon& polygon) { return triangulateRegion({polygon}); }

}  // namespace sp
