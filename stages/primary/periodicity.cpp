#include "stages/primary/periodicity.h"

#include <algorithm>
#include <cmath>

namespace sp {

double robustAmplitude(std::vector<double> values) {
  if (values.size() < 2) return 0;
  std::sort(values.begin(), values.end());
  auto at = [&](double f) { return values[static_cast<size_t>(std::lround(f * static_cast<double>(values.size() - 1)))]; };
  return 0.5 * (at(0.95) - at(0.05));
}

AutocorrelationPeak autocorrelationPeak(const std::vector<double>& values) {
  AutocorrelationPeak result;
  const size_t n = values.size();
  if (n < 3) return result;
  double mean = 0;
  for (double v : values) mean += v / static_cast<double>(n);
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = values[i] - mean;
  auto r = [&](size_t k) {
    double sum = 0;
    for (size_t i = 0; i + k < n; ++i) sum += x[i] * x[i + k];
    return sum;
  };
  const double r0 = r(0);
  if (r0 <= 0) return result;
  std::vector<double> rho(n);
  for (size_t k = 0; k < n; ++k) rho[k] = r(k) / r0;
  size_t zero = 1;
  while (zero < n && rho[zero] > 0) ++zero;
  if (zero >= n) return result;
  result.zeroLag = static_cast<int>(zero);
  for (size_t k = zero + 1; k + 1 < n; ++k)
    if (rho[k] > rho[k - 1] && rho[k] >= rho[k + 1]) {
      result.peakLag = static_cast<int>(k);
      result.peak = rho[k];
      break;
    }
  return result;
}

namespace {

// Value of the track at arc length s (linear between samples).
double valueAt(const JointTrack& t, double s) {
  auto it = std::lower_bound(t.s.begin(), t.s.end(), s);
  if (it == t.s.begin()) return t.value.front();
  if (it == t.s.end()) return t.value.back();
  size_t i = static_cast<size_t>(it - t.s.begin());
  double span = t.s[i] - t.s[i - 1];
  double f = span > 0 ? (s - t.s[i - 1]) / span : 1.0;
  return t.value[i - 1] + f * (t.value[i] - t.value[i - 1]);
}

// Reversals of direction that each span at least `hysteresis`.
int countReversals(const std::vector<double>& v, double hysteresis) {
  if (v.empty()) return 0;
  int reversals = 0, direction = 0;
  double low = v[0], high = v[0], extreme = v[0];
  for (double x : v) {
    if (direction == 0) {
      low = std::min(low, x);
      high = std::max(high, x);
      if (x - low >= hysteresis) { direction = 1; extreme = x; }
      else if (high - x >= hysteresis) { direction = -1; extreme = x; }
    } else if (direction > 0) {
      if (x > extreme) extreme = x;
      else if (extreme - x >= hysteresis) { ++reversals; direction = -1; extreme = x; }
    } else {
      if (x < extreme) extreme = x;
      else if (x - extreme >= hysteresis) { ++reversals; direction = 1; extreme = x; }
    }
  }
  return reversals;
}

}  // namespace

Periodicity measurePeriodicity(const JointTrack& track, double hysteresis, int n) {
  Periodicity p;
  p.hysteresis = hysteresis;
  if (track.s.size() < 2 || track.s.back() <= 0) return p;
  const double length = track.s.back();
  std::vector<double> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = valueAt(track, length * i / (n - 1));
  p.amplitude = robustAmplitude(x);
  p.cyclesPerMetre = countReversals(x, hysteresis) / 2.0 / length;
  // Remove the least-squares line so a drift is not mistaken for a slow cycle.
  double mi = (n - 1) / 2.0, sx = 0, sxx = 0, sxy = 0, mean = 0;
  for (int i = 0; i < n; ++i) mean += x[static_cast<size_t>(i)] / n;
  for (int i = 0; i < n; ++i) {
    double d = i - mi;
    sxx += d * d;
    sxy += d * (x[static_cast<size_t>(i)] - mean);
    sx += d;
  }
  double slope = sxx > 0 ? sxy / sxx : 0;
  for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] -= mean + slope * (i - mi);
  std::vector<double> power(static_cast<size_t>(n / 2 + 1), 0.0);
  double total = 0;
  for (int k = 1; k <= n / 2; ++k) {
    double re = 0, im = 0;
    for (int i = 0; i < n; ++i) {
      double a = 2 * M_PI * k * i / n;
      re += x[static_cast<size_t>(i)] * std::cos(a);
      im -= x[static_cast<size_t>(i)] * std::sin(a);
    }
    power[static_cast<size_t>(k)] = re * re + im * im;
    total += power[static_cast<size_t>(k)];
  }
  if (total <= 0) return p;
  int best = 1;
  for (int k = 1; k <= n / 2; ++k)
    if (power[static_cast<size_t>(k)] > power[static_cast<size_t>(best)]) best = k;
  double line = power[static_cast<size_t>(best)];
  if (best > 1) line += power[static_cast<size_t>(best - 1)];
  if (best < n / 2) line += power[static_cast<size_t>(best + 1)];
  p.powerShare = line / total;
  // n samples span `length` over n - 1 intervals: bin k is k cycles per n/(n-1) * length.
  p.dominantCycles = best * (n - 1.0) / n;
  p.dominantPerMetre = p.dominantCycles / length;
  return p;
}

}  // namespace sp
