#include "motion/timed_path.h"

#include <algorithm>

namespace sp {

namespace {

// Second derivatives at the knots of the not-a-knot cubic spline through (t[i], y[i]).
std::vector<double> splineSecondDerivatives(const std::vector<double>& t, const std::vector<double>& y) {
  const size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;  // a line
  std::vector<double> h(n - 1), slope(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) h[i] = t[i + 1] - t[i], slope[i] = (y[i + 1] - y[i]) / h[i];
  if (n == 3) {  // the parabola through the three points
    const double c = 2 * (slope[1] - slope[0]) / (h[0] + h[1]);
    return {c, c, c};
  }
  // Unknowns m[1..n-2]; rows i = 1..n-2: h[i-1] m[i-1] + 2 (h[i-1] + h[i]) m[i] + h[i] m[i+1] = rhs,
  // with m[0] and m[n-1] eliminated by not-a-knot (the third derivative continuous at t[1], t[n-2]).
  const size_t k = n - 2;
  std::vector<double> lower(k, 0), diag(k), upper(k, 0), rhs(k);
  for (size_t r = 0; r < k; ++r) {
    const size_t i = r + 1;
    lower[r] = h[i - 1], diag[r] = 2 * (h[i - 1] + h[i]), upper[r] = h[i];
    rhs[r] = 6 * (slope[i] - slope[i - 1]);
  }
  // m[0] = m[1] + h0/h1 (m[1] - m[2]); m[n-1] = m[n-2] + h[n-2]/h[n-3] (m[n-2] - m[n-3]).
  const double a = h[0] / h[1], b = h[n - 2] / h[n - 3];
  diag[0] += lower[0] * (1 + a);
  if (k > 1) upper[0] -= lower[0] * a;
  diag[k - 1] += upper[k - 1] * (1 + b);
  if (k > 1) lower[k - 1] -= upper[k - 1] * b;
  if (k == 1) {  // four points: one cubic, both ends eliminated into the same row
    m[1] = rhs[0] / diag[0];
  } else {
    for (size_t r = 1; r < k; ++r) {  // Thomas algorithm
      const double w = lower[r] / diag[r - 1];
      diag[r] -= w * upper[r - 1];
      rhs[r] -= w * rhs[r - 1];
    }
    m[k] = rhs[k - 1] / diag[k - 1];
    for (size_t r = k - 1; r-- > 0;) m[r + 1] = (rhs[r] - upper[r] * m[r + 2]) / diag[r];
  }
  m[0] = m[1] + a * (m[1] - m[2]);
  m[n - 1] = m[n - 2] + b * (m[n - 2] - m[n - 3]);
  return m;
}

}  // namespace

TimedPathSampler::TimedPathSampler(std::vector<TimedConfiguration> frames) : frames_(std::move(frames)) {
  const size_t n = frames_.size();
  second_.assign(n, Configuration{});
  std::vector<double> t(n), y(n);
  for (size_t i = 0; i < n; ++i) t[i] = frames_[i].t;
  for (int d = 0; d < kDof; ++d) {
    for (size_t i = 0; i < n; ++i) y[i] = frames_[i].q[d];
    const std::vector<double> m = splineSecondDerivatives(t, y);
    for (size_t i = 0; i < n; ++i) second_[i][d] = m[i];
  }
}

Configuration TimedPathSampler::at(double t) const {
  const size_t n = frames_.size();
  if (n == 1) return frames_.front().q;
  Configuration q{};
  // The segment [i, i + 1] holding t (the end segments for times outside).
  size_t i = 0;
  if (t >= frames_.back().t) {
    i = n - 2;
  } else if (t > frames_.front().t) {
    auto upper = std::upper_bound(frames_.begin(), frames_.end(), t,
                                  [](double value, const TimedConfiguration& f) { return value < f.t; });
    i = static_cast<size_t>(upper - frames_.begin()) - 1;
  }
  const double t0 = frames_[i].t, t1 = frames_[i + 1].t, h = t1 - t0;
  for (int d = 0; d < kDof; ++d) {
    const double y0 = frames_[i].q[d], y1 = frames_[i + 1].q[d], m0 = second_[i][d], m1 = second_[i + 1][d];
    if (t < frames_.front().t || t > frames_.back().t) {  // straight on at the end velocity
      const bool before = t < frames_.front().t;
      const double slope = (y1 - y0) / h + (before ? -h * (2 * m0 + m1) / 6 : h * (m0 + 2 * m1) / 6);
      const double yEnd = before ? y0 : y1, tEnd = before ? t0 : t1;
      q[d] = yEnd + slope * (t - tEnd);
      continue;
    }
    const double a = (t1 - t) / h, b = (t - t0) / h;
    q[d] = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6;
  }
  return q;
}

}  // namespace sp
