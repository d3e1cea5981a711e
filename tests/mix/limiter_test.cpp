#include "stages/mix/limiter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sp {

namespace {

// A stereo sine of `amplitude`, `seconds` long at 48 kHz.
std::vector<float> sine(double amplitude, double seconds, double hz = 220) {
  std::vector<float> s(static_cast<size_t>(seconds * 48000) * 2);
  for (size_t f = 0; f < s.size() / 2; ++f) {
    float v = static_cast<float>(amplitude * std::sin(6.283185307179586 * hz * f / 48000.0));
    s[2 * f] = v;
    s[2 * f + 1] = 0.5f * v;
  }
  return s;
}

float peakOf(const std::vector<float>& s) {
  float p = 0;
  for (float v : s) p = std::max(p, std::fabs(v));
  return p;
}

}  // namespace

TEST(Limiter, LeavesAMixUnderTheCeilingAlone) {
  auto s = sine(0.5, 0.5);
  auto before = s;
  LimiterResult r = limitPeaks(s, 2);
  EXPECT_EQ(s, before);
  EXPECT_EQ(r.limitedFrames, 0);
  EXPECT_FLOAT_EQ(r.minGain, 1.0f);
}

TEST(Limiter, KeepsALoudMixUnderTheCeilingWithASmoothGainNotByClipping) {
  // Quiet, then twice full scale, then quiet again.
  auto s = sine(0.3, 1.0);
  for (size_t f = 24000; f < 48000 * 2 / 2 && 2 * f + 1 < s.size(); ++f) {
    s[2 * f] *= 2.0f / 0.3f;
    s[2 * f + 1] *= 2.0f / 0.3f;
  }
  auto before = s;
  LimiterSettings settings;
  LimiterResult r = limitPeaks(s, 2, settings);
  EXPECT_LE(peakOf(s), settings.ceiling);
  EXPECT_GT(peakOf(s), settings.ceiling * 0.95f);  // it limits to the ceiling, not far below
  EXPECT_LT(r.minGain, 0.5f);
  // The gain (output / input) is the same on both channels and changes by at most one
  // look-ahead's step per sample: no clicks, and no flat tops (which clipping would make).
  double last = 1;
  double steepest = 0;
  for (size_t f = 0; f < s.size() / 2; ++f) {
    if (std::fabs(before[2 * f]) < 0.05f) continue;
    double g = s[2 * f] / before[2 * f];
    EXPECT_NEAR(g, s[2 * f + 1] / before[2 * f + 1], 1e-4);
    steepest = std::max(steepest, std::fabs(g - last) / 1.0);
    last = g;
  }
  EXPECT_LT(steepest, 0.05);
  long atCeiling = std::count_if(s.begin(), s.end(), [&](float v) { return std::fabs(v) >= settings.ceiling - 1e-6f; });
  EXPECT_LT(atCeiling, 200) << "a clipped sine would sit at the ceiling for thousands of samples";
}

TEST(Limiter, AttacksBeforeAPeakInTheFirstSamples) {
  std::vector<float> s(2 * 2000, 0.0f);
  s[2 * 10] = 3.0f;  // a peak inside the first look-ahead window
  s[2 * 10 + 1] = -3.0f;
  LimiterSettings settings;
  limitPeaks(s, 2, settings);
  EXPECT_LE(peakOf(s), settings.ceiling);
  EXPECT_GT(std::fabs(s[2 * 10]), 0.5f);
}

}  // namespace sp
