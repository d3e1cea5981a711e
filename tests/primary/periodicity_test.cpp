// The autocorrelation measure of periodicity (issue 13): the first peak of the normalised
// autocorrelation after its first zero crossing, over the sample index.
#include <gtest/gtest.h>

#include <cmath>

#include "stages/primary/periodicity.h"

namespace sp {
namespace {

std::vector<double> sine(int n, double cycles, double phaseJumpAt = -1, double jump = 0) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    double phase = 2 * M_PI * cycles * i / n + (phaseJumpAt >= 0 && i >= phaseJumpAt * n ? jump : 0);
    v.push_back(0.5 * std::sin(phase));
  }
  return v;
}

TEST(AutocorrelationPeak, ASteadySwingIsPeriodicAtItsPeriod) {
  AutocorrelationPeak a = autocorrelationPeak(sine(200, 3.5));
  EXPECT_TRUE(a.periodic()) << a.peak;
  EXPECT_NEAR(a.peakLag, 200 / 3.5, 2);
  EXPECT_NEAR(a.zeroLag, 200 / 3.5 / 4, 2);
  // The biased estimate: a pure sine's peak at lag T is 1 - T / n.
  EXPECT_NEAR(a.peak, 1 - 1 / 3.5, 0.03);
}

TEST(AutocorrelationPeak, AHalfCycleBreakInTheMiddleIsNotPeriodic) {
  AutocorrelationPeak a = autocorrelationPeak(sine(200, 3.5, 0.5, M_PI));
  EXPECT_FALSE(a.periodic()) << a.peak;
}

TEST(AutocorrelationPeak, ADriftOrAFlatLineIsNotPeriodic) {
  std::vector<double> ramp, flat(100, 0.3);
  for (int i = 0; i < 200; ++i) ramp.push_back(0.001 * i);
  EXPECT_FALSE(autocorrelationPeak(ramp).periodic());
  EXPECT_EQ(autocorrelationPeak(flat).peak, 0);
  EXPECT_EQ(autocorrelationPeak({}).peak, 0);
}

}  // namespace
}  // namespace sp
