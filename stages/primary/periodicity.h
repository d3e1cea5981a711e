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

// Half the 5-95 percentile range of values.
double robustAmplitude(std::vector<double> values);

}  // namespace sp
