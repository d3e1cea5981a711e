// Helpers for the legs tests: the shipped scenes, synthetic trajectories, and an independent
// polygon-overlap check (plain geometry, no FCL) for motion.json outlines.
#pragma once

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../test_support.h"
#include "motion/timed_path.h"
#include "pipeline/file_system.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/legs/legs_stage.h"
#include "stages/parse/parse_stage.h"
#include "stages/parse/scene_parser.h"
#include "stages/primary/primary_stage.h"
#include "stages/secondary/secondary_stage.h"

namespace sp::legs_testing {

using sp::testing::shippedScene;
using sp::testing::sourceDir;

// Builds `scene` through parse, primary, secondary and legs into `outDir` (the scene's folder).
inline Status buildThroughLegs(const std::string& scene, const std::string& outDir,
                               std::vector<StageOutcome>& outcomes, int jobs = 1) {
  RealFileSystem fs;
  SilentProgress progress;
  StageEngine engine(fs, progress);
  SP_RETURN_IF_ERROR(engine.add(makeParseStage()));
  SP_RETURN_IF_ERROR(engine.add(makePrimaryStage()));
  SP_RETURN_IF_ERROR(engine.add(makeSecondaryStage()));
  SP_RETURN_IF_ERROR(engine.add(makeLegsStage()));
  BuildOptions options;
  options.jobs = jobs;
  outcomes.clear();
  return engine.build(scene, outDir, options, "", outcomes);
}

// A trajectory sampled at `fps` from a function of time over [0, duration].
inline std::vector<TimedConfiguration> sampleTrajectory(double fps, double duration,
                                                        const std::function<Configuration(double)>& q) {
  std::vector<TimedConfiguration> frames;
  const long count = static_cast<long>(std::floor(duration * fps + 1e-9)) + 1;
  for (long i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / fps;
    frames.push_back({t, q(t)});
  }
  return frames;
}

// Smooth 0 -> 1 over [0, 1] (zero velocity at both ends).
inline double smoothStep(double s) {
  s = std::fmin(1.0, std::fmax(0.0, s));
  return s * s * (3 - 2 * s);
}

// The Pearson correlation of two equally long sequences (0 where either is constant).
inline double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || a.size() != b.size()) return 0;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(a.size()), mb /= static_cast<double>(b.size());
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// True when segments ab and cd cross at a point inside both (touching ends do not count).
inline bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                          const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Even-odd point-in-polygon test.
inline bool pointInside(const Eigen::Vector2d& p, const Polygon& polygon) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

// A polygon from motion.json's or scene.json's [[x, y], ...].
inline Polygon polygonOf(const nlohmann::json& points) {
  Polygon p;
  for (auto& xy : points) p.emplace_back(xy[0].get<double>(), xy[1].get<double>());
  return p;
}

// True when two simple polygons (concave allowed) overlap: an edge crossing or one inside the other.
inline bool polygonsOverlap(const Polygon& p, const Polygon& q) {
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < q.size(); ++j)
      if (segmentsCross(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()])) return true;
  return pointInside(p.front(), q) || pointInside(q.front(), p);
}

}  // namespace sp::legs_testing
