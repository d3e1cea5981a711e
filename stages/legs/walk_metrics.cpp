#include "stages/legs/walk_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "pipeline/kinematics.h"
#include "stages/legs/ground_surface.h"

namespace sp {

namespace {

constexpr double kOnSurface = 0.01;     // m: a foot this close to the surface is on it
constexpr double kMovingSpeed = 0.05;   // m/s: a pelvis faster than this is walking

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double r = p * static_cast<double>(values.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(r));
  const size_t j = std::min(i + 1, values.size() - 1);
  return values[i] + (r - static_cast<double>(i)) * (values[j] - values[i]);
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2) return 0;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(n), mb /= static_cast<double>(n);
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb);
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

// A foot's height above the surface (0 when it touches or dips in) and its lowest vertex.
struct FootReading {
  double clearance = std::numeric_limits<double>::infinity();
  size_t lowest = 0;
};

FootReading readFoot(const Polygon& outline, const GroundSurface& surface) {
  FootReading r;
  for (size_t v = 0; v < outline.size(); ++v) {
    const Eigen::Vector2d& p = outline[v];
    auto h = surface.heightBelow(p.x(), p.y() + 0.05);  // a vertex dipped in still finds its surface
    if (!h) continue;
    const double c = std::max(0.0, p.y() - *h);
    if (c < r.clearance) r.clearance = c, r.lowest = v;
  }
  return r;
}

}  // namespace

WalkMetrics measureWalk(const Puppet& puppet, const NamedPolygons& obstacles,
                        const std::vector<TimedConfiguration>& frames, const std::vector<int>& facings,
                        const std::vector<int>& plantedFeet) {
  auto facingOf = [&](size_t i) { return i < facings.size() ? facings[i] : 1; };
  WalkMetrics m;
  m.frames = static_cast<long>(frames.size());
  if (frames.empty()) return m;
  const Kinematics kinematics(puppet);
  const GroundSurface surface(obstacles);
  const int feet[2] = {8, 10};
  std::vector<std::vector<Polygon>> footOutlines(2);
  std::vector<std::vector<FootReading>> readings(2);
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::vector<Polygon> outlines = kinematics.worldOutlines(frames[i].q, facingOf(i));
    for (int k = 0; k < 2; ++k) {
      footOutlines[k].push_back(outlines[static_cast<size_t>(feet[k] - 1)]);
      readings[k].push_back(readFoot(footOutlines[k].back(), surface));
    }
  }
  std::vector<double> lower;
  long onSurface = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const double c = std::min(readings[0][i].clearance, readings[1][i].clearance);
    if (!std::isfinite(c)) continue;
    lower.push_back(c);
    if (c <= kOnSurface) ++onSurface;
  }
  m.lowerFootOnSurface = lower.empty() ? 0 : static_cast<double>(onSurface) / static_cast<double>(lower.size());
  m.lowerFootClearanceP95 = percentile(lower, 0.95);

  auto near = [&](int k, size_t i) { return readings[k][i].clearance <= kOnSurface; };
  auto planted = [&](int k, size_t i) {  // the pair of frames i - 1, i
    if (plantedFeet.size() == frames.size()) return ((plantedFeet[i - 1] & plantedFeet[i]) >> k & 1) != 0;
    return near(k, i - 1) && near(k, i) && ((i >= 2 && near(k, i - 2)) || (i + 1 < frames.size() && near(k, i + 1)));
  };
  std::vector<double> slips, nearSlips;
  for (int k = 0; k < 2; ++k)
    for (size_t i = 1; i < frames.size(); ++i) {
      if (facingOf(i) != facingOf(i - 1)) continue;  // the flip carries the foot, it does not slide
      const size_t v = readings[k][i - 1].lowest;
      const double travel = (footOutlines[k][i][v] - footOutlines[k][i - 1][v]).norm();
      if (near(k, i - 1) && near(k, i)) nearSlips.push_back(travel);
      if (planted(k, i)) slips.push_back(travel);
    }
  m.plantedSlipP95 = percentile(slips, 0.95);
  m.nearSurfaceSlipP95 = percentile(nearSlips, 0.95);

  std::vector<double> j7, j9, steps;
  for (size_t i = 0; i < frames.size(); ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = i == 0 ? std::min<size_t>(1, frames.size() - 1) : i;
    const double dt = frames[b].t - frames[a].t;
    const double dist = std::hypot(frames[b].q[0] - frames[a].q[0], frames[b].q[1] - frames[a].q[1]);
    if (i > 0) steps.push_back(dist);
    if (dt > 0 && dist / dt > kMovingSpeed) {
      j7.push_back(frames[i].q[configIndexOfJoint(7)]);
      j9.push_back(frames[i].q[configIndexOfJoint(9)]);
    }
  }
  m.movingFrames = static_cast<long>(j7.size());
  m.thighCorrelation = correlation(j7, j9);
  if (!j7.empty()) m.nearThighRange = *std::max_element(j7.begin(), j7.end()) - *std::min_element(j7.begin(), j7.end());

  std::vector<double> second;
  for (size_t i = 1; i + 1 < frames.size(); ++i)
    for (int joint = 7; joint <= 10; ++joint) {
      const int d = configIndexOfJoint(joint);
      second.push_back(std::abs(frames[i + 1].q[d] - 2 * frames[i].q[d] + frames[i - 1].q[d]));
    }
  m.legSecondDifferenceP99 = percentile(second, 0.99);

  std::vector<double> moving;
  for (double s : steps)
    if (s > 0) moving.push_back(s);
  const double median = percentile(moving, 0.5);
  std::vector<double> ratios;
  for (size_t i = 1; i < steps.size(); ++i)
    if (median > 0 && (steps[i] > 0 || steps[i - 1] > 0)) ratios.push_back(std::abs(steps[i] - steps[i - 1]) / median);
  m.pelvisStepRatioP99 = percentile(ratios, 0.99);
  return m;
}

std::string walkMetricsLine(const WalkMetrics& m) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << "walk: lower foot within 1 cm " << 100 * m.lowerFootOnSurface << "% of frames (target >= 90), p95 clearance "
    << 100 * m.lowerFootClearanceP95 << " cm (<= 1); planted slip p95 " << 1000 * m.plantedSlipP95
    << " mm (<= 4; any foot within 1 cm " << 1000 * m.nearSurfaceSlipP95 << " mm); j7/j9 correlation ";
  s.precision(2);
  s << m.thighCorrelation << " (<= -0.3), near thigh range ";
  s.precision(1);
  s << m.nearThighRange * 180 / M_PI << " deg (>= 15) over " << m.movingFrames << " moving frames; leg 2nd diff p99 ";
  s.precision(3);
  s << m.legSecondDifferenceP99 << " rad/frame^2 (<= 0.08); pelvis step ratio p99 ";
  s.precision(2);
  s << m.pelvisStepRatioP99 << " (<= 0.5)";
  return s.str();
}

}  // namespace sp
