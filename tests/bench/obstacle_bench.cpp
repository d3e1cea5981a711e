// obstacle_bench: preparing an obstacle of 2,000 / 20,000 / 200,000 outline points for the
// collision world: the triangulation (CGAL's constrained Delaunay, motion/triangulate.h) side by
// side with the ear clipping it replaced (kept below, only here), and the whole preparation
// (triangles plus their FCL prisms, CollisionWorld's constructor less the puppet's own parts).
// The former method runs up to --old-max points (it is quadratic: 200,000 would take minutes).
// Prints figures; asserts nothing.
//
//   obstacle_bench [--old-max 20000] [--sizes 2000,20000,200000]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>
#include <time.h>

#include "motion/collision_world.h"
#include "motion/triangulate.h"
#include "pipeline/file_system.h"
#include "stages/parse/puppet_parser.h"

namespace {

using sp::Polygon;
using sp::Triangle2;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// CPU seconds of this thread (all the work here is on one): on a busy machine the wall time
// also counts the waits for a core.
double cpuNow() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
std::string loadAverage() {
  std::string text = "?";
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    char buffer[64] = {0};
    if (std::fgets(buffer, sizeof buffer, f)) text = std::string(buffer, std::strcspn(buffer, "\n"));
    std::fclose(f);
  }
  return text;
}

// An outline like a traced carving: a rim with coarse and fine scallops (concave everywhere,
// star-shaped about the origin so it is simple), n points, metres.
Polygon carvedOutline(int n) {
  Polygon p;
  p.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const double r = 1.0 + 0.2 * std::sin(37 * a) + 0.05 * std::sin(n / 7.0 * a) + 0.02 * std::sin(n / 2.0 * a + 0.3);
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

// The former triangulation (ear clipping, O(n^2) and worse), unchanged, for comparison.
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}
bool insideTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::Vector2d& c) {
  const double eps = 1e-12;
  return cross(a, b, p) >= -eps && cross(b, c, p) >= -eps && cross(c, a, p) >= -eps;
}
std::vector<Triangle2> earClipping(const Polygon& polygon) {
  Polygon ring;
  for (auto& p : polygon)
    if (ring.empty() || (p - ring.back()).norm() > 1e-12) ring.push_back(p);
  while (ring.size() > 1 && (ring.front() - ring.back()).norm() <= 1e-12) ring.pop_back();
  std::vector<Triangle2> triangles;
  if (ring.size() < 3) return triangles;
  if (sp::signedDoubleArea(ring) < 0) ring = Polygon(ring.rbegin(), ring.rend());
  const double collinear = 1e-14;
  while (ring.size() > 3) {
    const size_t n = ring.size();
    bool clipped = false;
    for (size_t i = 0; i < n && !clipped; ++i) {
      const auto& a = ring[(i + n - 1) % n];
      const auto& b = ring[i];
      const auto& c = ring[(i + 1) % n];
      double turn = cross(a, b, c);
      if (std::fabs(turn) <= collinear) {
        ring.erase(ring.begin() + static_cast<long>(i));
        clipped = true;
        break;
      }
      if (turn < 0) continue;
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
    if (!clipped) {
      for (size_t i = 1; i + 1 < ring.size(); ++i) triangles.push_back({ring[0], ring[i], ring[i + 1]});
      return triangles;
    }
  }
  if (std::fabs(cross(ring[0], ring[1], ring[2])) > collinear) triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

double coveredArea(const std::vector<Triangle2>& triangles) {
  double area = 0;
  for (auto& t : triangles) area += 0.5 * sp::signedDoubleArea({t[0], t[1], t[2]});
  return area;
}

}  // namespace

int main(int argc, char** argv) {
  int oldMax = 20000;
  std::vector<int> sizes{2000, 20000, 200000};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--old-max")) oldMax = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--sizes")) {
      sizes.clear();
      std::stringstream list(argv[i + 1]);
      for (std::string item; std::getline(list, item, ',');) sizes.push_back(std::atoi(item.c_str()));
    }
  }
  sp::RealFileSystem fs;
  sp::ParseDeps deps;
  auto puppet = sp::parsePuppetFile(fs, SHADOWPLAY_SOURCE_DIR "/puppets/scholar/puppet.yaml", deps);
  if (!puppet.isOk()) {
    std::fprintf(stderr, "obstacle_bench: %s\n", puppet.status().message().c_str());
    return 1;
  }
  // Every CollisionWorld also prepares the puppet's own parts: timed alone for comparison.
  auto t0 = Clock::now();
  { sp::CollisionWorld bare(std::vector<std::pair<std::string, Polygon>>{}, *puppet); }
  const double partsOnly = since(t0);

  std::printf("obstacle_bench: load average %s; wall seconds (CPU seconds)\n", loadAverage().c_str());
  std::printf("%8s | %20s %9s | %20s %9s | %20s | %s\n", "points", "CDT s", "triangles", "ear clip s", "triangles",
              "prepare s", "area: outline / CDT / ear clip");
  for (int n : sizes) {
    const Polygon outline = carvedOutline(n);
    t0 = Clock::now();
    double c0 = cpuNow();
    auto cdt = sp::triangulatePolygon(outline);
    const double cdtSeconds = since(t0), cdtCpu = cpuNow() - c0;
    char oldTime[48] = "skipped", oldCount[32] = "-", oldArea[32] = "-";
    if (n <= oldMax) {
      t0 = Clock::now();
      c0 = cpuNow();
      auto old = earClipping(outline);
      const double oldCpu = cpuNow() - c0;
      std::snprintf(oldTime, sizeof oldTime, "%.3f (%.3f)", since(t0), oldCpu);
      std::snprintf(oldCount, sizeof oldCount, "%zu", old.size());
      std::snprintf(oldArea, sizeof oldArea, "%.9f", coveredArea(old));
    }
    t0 = Clock::now();
    c0 = cpuNow();
    size_t hits = 0;
    {
      sp::CollisionWorld world({{"carving", outline}}, *puppet);
      hits += world.polygonContact({{0.95, -0.01}, {1.05, -0.01}, {1.05, 0.01}, {0.95, 0.01}}).has_value();
    }
    const double prepare = since(t0), prepareCpu = cpuNow() - c0;
    char cdtTime[48], prepareTime[48];
    std::snprintf(cdtTime, sizeof cdtTime, "%.3f (%.3f)", cdtSeconds, cdtCpu);
    std::snprintf(prepareTime, sizeof prepareTime, "%.3f (%.3f)", prepare, prepareCpu);
    std::printf("%8d | %20s %9zu | %20s %9s | %20s | %.9f / %.9f / %s%s\n", n, cdtTime, cdt.size(), oldTime,
                oldCount, prepareTime, 0.5 * sp::signedDoubleArea(outline), coveredArea(cdt), oldArea,
                hits ? "" : "  (rim probe missed!)");
    std::fflush(stdout);
  }
  std::printf("(prepare: a CollisionWorld with the one obstacle and one probe; of it, the puppet's own parts take %.3f s)\n"
              "load average at the end: %s\n",
              partsOnly, loadAverage().c_str());
  return 0;
}
