#include "stages/legs/retiming.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace sp {

namespace {

constexpr float kUnreachable = std::numeric_limits<float>::infinity();

// Positions (in substeps) for the frames a..b of one segment, or the frame the search could not
// get past. Position a*S and b*S are fixed.
struct SegmentResult {
  bool ok = false;
  std::vector<long> steps;  // b - a + 1 positions in substeps
  long blockedFrame = -1;
};

SegmentResult retimeSegment(const RetimingRequest& r, long a, long b, long maxChange) {
  const long S = r.substeps;
  const long first = a * S, last = b * S;
  const long positions = last - first + 1;
  const long maxStep = std::max<long>(1, static_cast<long>(std::floor(r.maxSpeed * S + 1e-9)));
  const long speeds = maxStep + 1;
  const long frames = b - a + 1;
  // cost[(p * speeds + d)] of the current frame; back[(i, p, d)] = the previous frame's speed.
  std::vector<float> cost(static_cast<size_t>(positions * speeds), kUnreachable), next(cost.size());
  std::vector<unsigned char> back(static_cast<size_t>(frames * positions * speeds), 0);
  std::vector<signed char> clearMemo(static_cast<size_t>(frames * positions), -1);
  auto clear = [&](long i, long p) {
    signed char& m = clearMemo[static_cast<size_t>(i * positions + p)];
    if (m < 0) m = r.clear(a + i, static_cast<double>(first + p) / static_cast<double>(S)) ? 1 : 0;
    return m == 1;
  };
  SegmentResult result;
  if (!clear(0, 0)) {
    result.blockedFrame = a;
    return result;
  }
  cost[static_cast<size_t>(0 * speeds + S)] = 0;  // at rest on its own timing: speed S
  for (long i = 1; i < frames; ++i) {
    std::fill(next.begin(), next.end(), kUnreachable);
    bool any = false;
    // Positions from which the segment's end is still reachable at the top speed.
    const long remaining = frames - 1 - i;
    for (long p = 0; p < positions; ++p) {
      if (last - (first + p) > remaining * maxStep) continue;
      bool cleared = false, checked = false;
      for (long d = 0; d <= maxStep && d <= p; ++d) {
        const long from = p - d;
        float best = kUnreachable;
        unsigned char bestSpeed = 0;
        for (long e = std::max(0L, d - maxChange); e <= std::min(maxStep, d + maxChange); ++e) {
          const float c = cost[static_cast<size_t>(from * speeds + e)];
          if (c == kUnreachable) continue;
          const float total = c + static_cast<float>(r.smoothness) * static_cast<float>(std::abs(d - e)) / S;
          if (total < best) best = total, bestSpeed = static_cast<unsigned char>(e);
        }
        if (best == kUnreachable) continue;
        if (!checked) cleared = clear(i, p), checked = true;
        if (!cleared) break;
        const float lag = static_cast<float>(std::abs(first + p - (a + i) * S)) / S;
        next[static_cast<size_t>(p * speeds + d)] = best + lag;
        back[static_cast<size_t>((i * positions + p) * speeds + d)] = bestSpeed;
        any = true;
      }
    }
    cost.swap(next);
    if (!any) {
      result.blockedFrame = a + i;
      return result;
    }
  }
  // The end: position `last`, at a speed the next segment (which starts on its own timing) can
  // follow.
  float best = kUnreachable;
  long bestSpeed = -1;
  for (long d = std::max(0L, S - maxChange); d <= std::min(maxStep, S + maxChange); ++d) {
    const float c = cost[static_cast<size_t>((positions - 1) * speeds + d)];
    if (c < best) best = c, bestSpeed = d;
  }
  if (bestSpeed < 0) {
    result.blockedFrame = b;
    return result;
  }
  result.steps.assign(static_cast<size_t>(frames), 0);
  long p = positions - 1, d = bestSpeed;
  for (long i = frames - 1; i >= 0; --i) {
    result.steps[static_cast<size_t>(i)] = first + p;
    if (i == 0) break;
    const long e = back[static_cast<size_t>((i * positions + p) * speeds + d)];
    p -= d;
    d = e;
  }
  result.ok = true;
  return result;
}

}  // namespace

Retiming retimeAlongPath(const RetimingRequest& request) {
  Retiming out;
  const long n = request.frames;
  out.position.resize(static_cast<size_t>(std::max<long>(n, 0)));
  for (long i = 0; i < n; ++i) out.position[static_cast<size_t>(i)] = static_cast<double>(i);
  if (n <= 0) return out;
  bool original = true;
  for (long i = 0; i < n && original; ++i) original = request.clear(i, static_cast<double>(i));
  if (original) return out;

  std::set<long> anchors{0, n - 1};
  for (long k : request.anchors)
    if (k >= 0 && k < n) anchors.insert(k);
  const std::vector<long> cuts(anchors.begin(), anchors.end());
  for (size_t s = 0; s + 1 < cuts.size(); ++s) {
    const long a = cuts[s], b = cuts[s + 1];
    bool clearAsIs = true;
    for (long i = a; i <= b && clearAsIs; ++i) clearAsIs = request.clear(i, static_cast<double>(i));
    if (clearAsIs) continue;
    const long maxStep = static_cast<long>(std::floor(request.maxSpeed * request.substeps + 1e-9));
    SegmentResult segment = retimeSegment(request, a, b, request.maxSpeedChange > 0 ? request.maxSpeedChange : maxStep);
    if (!segment.ok && request.maxSpeedChange > 0) segment = retimeSegment(request, a, b, maxStep);
    if (!segment.ok) {
      out.outcome = RetimingOutcome::kBlocked;
      out.blockedFrame = segment.blockedFrame;
      return out;
    }
    for (long i = a; i <= b; ++i)
      out.position[static_cast<size_t>(i)] =
          static_cast<double>(segment.steps[static_cast<size_t>(i - a)]) / request.substeps;
  }
  out.outcome = RetimingOutcome::kRetimed;
  for (long i = 0; i < n; ++i) out.framesChanged += out.position[static_cast<size_t>(i)] != static_cast<double>(i);
  return out;
}

}  // namespace sp
