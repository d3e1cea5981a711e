// Measures of how periodic a joint's track along a path is (for the paper's Figure 8).
#pragma once

#include <vector>

namespace sp {

// One joint along a path, sampled at the pelvis's arc length s (m).
struct JointTrack {
  std::vector<double> s;      // cumulative pelvis travel, m, non-decreasing
  std::vector<double> value;  // joint angle, rad
};

struct Periodicity {
  double cyclesPerMetre = 0;   // full swings (two reversals of at least `hysteresis`) per metre
  double dominantPerMetre = 0; // frequency of the strongest spectral line, cycles per metre
  double dominantCycles = 0;   // the same, as cycles over the whole path
  double powerShare = 0;       // share of the detrended signal's power in that line (+-1 bin)
  double amplitude = 0;        // half the 5-95 percentile range, rad
  double hysteresis = 0;       // smallest swing that counts, rad
  // Periodic: at least two cycles over the path, at least 40% of the power in one line, and a
  // swing (amplitude) of at least the hysteresis, so a faint wiggle does not count.
  bool periodic() const { return dominantCycles >= 2 && powerShare >= 0.4 && amplitude >= hysteresis; }
};

// Resamples the track uniformly in s (n points), removes the linear trend and takes its DFT.
Periodicity measurePeriodicity(const JointTrack& track, double hysteresis = 0.1, int n = 256);

// The autocorrelation test for periodicity (issue 13's outside measure): the normalised
// autocorrelation r(k) = sum_i x_i x_{i+k} / sum_i x_i^2 of the mean-removed samples over their
// index, its first zero crossing, and its first peak after that crossing.
struct AutocorrelationPeak {
  int zeroLag = 0;   // first lag with r <= 0; 0 when r never falls to 0
  int peakLag = 0;   // first local maximum of r after zeroLag; 0 when there is none
  double peak = 0;   // r at peakLag
  // Periodic: the first peak after the first zero crossing is at least 0.5.
  bool periodic() const { return peak >= 0.5; }
};

// The autocorrelation peak of `values` taken in order (the path index, not the arc length).
AutocorrelationPeak autocorrelationPeak(const std::vector<double>& values);

// Half the 5-95 percentile range of values.
double robustAmplitude(std::vector<double> values);

}  // namespace sp
