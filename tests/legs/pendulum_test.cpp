// The pendulum model of section 5.1 on its own: equation (1), the driven swing and its decay.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stages/legs/leg_pendulum.h"

namespace sp {
namespace {

// Pivot path: accelerates at `accel` for `t1`, brakes at -accel for `t1`, then rests.
double pivotX(double t, double accel, double t1) {
  if (t <= 0) return 0;
  if (t <= t1) return 0.5 * accel * t * t;
  const double v = accel * t1, x1 = 0.5 * accel * t1 * t1;
  if (t <= 2 * t1) return x1 + v * (t - t1) - 0.5 * accel * (t - t1) * (t - t1);
  return 2 * x1;
}

// Simulates a pendulum hanging from that pivot for `duration` at step h; returns the angles.
std::vector<double> simulate(const Pendulum& p, double accel, double t1, double duration, double h) {
  PendulumState s;
  std::vector<double> angles{s.angle};
  for (long k = 0; k * h < duration; ++k) {
    const double t = k * h;
    const Eigen::Vector2d x0(pivotX(t, accel, t1), 0), xp(pivotX(t + h, accel, t1), 0), xm(pivotX(t - h, accel, t1), 0);
    s = legPendulumStep(s, xp - x0, (xp - xm) / (2 * h), h, p);
    angles.push_back(s.angle);
  }
  return angles;
}

TEST(Pendulum, EquationOneRecoversTheAcceleration) {
  const Eigen::Vector2d v(0.3, -0.2), a(1.5, 4.0);
  const double dt = 0.02;
  const Eigen::Vector2d ds = v * dt + 0.5 * a * dt * dt;
  EXPECT_NEAR((pivotAcceleration(ds, v, dt) - a).norm(), 0.0, 1e-9);
}

TEST(Pendulum, HangsStillAndTiltsAgainstASteadyPull) {
  const Pendulum p{0.075, 2.0};
  // At rest nothing moves.
  EXPECT_EQ(pendulumAngularAcceleration(0.0, Eigen::Vector2d::Zero(), p), 0.0);
  // Gravity pulls a raised pendulum back: alpha = -g sin(angle) / r.
  EXPECT_NEAR(pendulumAngularAcceleration(0.3, Eigen::Vector2d::Zero(), p), -9.81 * std::sin(0.3) / 0.075, 1e-9);
  // A pivot accelerating steadily towards +x leaves the bob behind, at tan(angle) = -a / g.
  PendulumState s;
  const double a = 2.0, h = 1e-3;
  for (int k = 0; k < 10000; ++k) s = legPendulumStep(s, Eigen::Vector2d(a * h * h / 2 + a * k * h * h, 0), Eigen::Vector2d(a * k * h, 0), h, p);
  EXPECT_NEAR(s.angle, std::atan(-a / 9.81), 1e-3);
}

TEST(Pendulum, SwingsBackAfterThePivotStopsAndDecaysAtTheSmallAnglePeriod) {
  const Pendulum p{0.075, 2.0};  // the scholar's thigh
  const double h = 1e-3, t1 = 0.15, accel = 1.0;
  const std::vector<double> angles = simulate(p, accel, t1, 4.0, h);

  // While accelerating the bob lags behind (negative angle).
  EXPECT_LT(angles[static_cast<size_t>(0.1 / h)], -0.01);
  // After the stop: zero crossings and peaks of the free swing.
  const size_t stop = static_cast<size_t>(2 * t1 / h);
  std::vector<double> crossings, peaks;
  for (size_t k = stop + 1; k + 1 < angles.size(); ++k) {
    if ((angles[k - 1] < 0) != (angles[k] < 0)) {
      const double f = angles[k - 1] / (angles[k - 1] - angles[k]);
      crossings.push_back((static_cast<double>(k) - 1 + f) * h);
    }
    if (std::fabs(angles[k]) > std::fabs(angles[k - 1]) && std::fabs(angles[k]) >= std::fabs(angles[k + 1]) &&
        std::fabs(angles[k]) > 1e-5)
      peaks.push_back(std::fabs(angles[k]));
  }
  ASSERT_GE(crossings.size(), 6u);
  ASSERT_GE(peaks.size(), 6u);
  // It swings to both sides: forward after the braking.
  double maxForward = 0;
  for (size_t k = stop; k < angles.size(); ++k) maxForward = std::max(maxForward, angles[k]);
  EXPECT_GT(maxForward, 0.005);

  const double measured = 2 * (crossings[5] - crossings[1]) / 4;  // two crossings per period
  const double analytic = 2 * M_PI * std::sqrt(p.length / 9.81);
  EXPECT_NEAR(measured, analytic, 0.05 * analytic) << "measured " << measured << " s, analytic " << analytic << " s";
  // Each peak is smaller; over one period the amplitude falls by exp(-damping * T / 2).
  for (size_t i = 1; i < 6; ++i) EXPECT_LT(peaks[i], peaks[i - 1]);
  const double ratio = peaks[3] / peaks[1];
  EXPECT_NEAR(ratio, std::exp(-p.damping * analytic / 2), 0.1 * ratio);
  // And it settles: 3.7 s after the stop the swing is down to about exp(-3.7) of its size.
  EXPECT_LT(std::fabs(angles.back()), 0.05 * peaks[0]);
}

TEST(Pendulum, UndampedSmallSwingKeepsItsAmplitudeAndPeriod) {
  const Pendulum p{0.09, 0.0};  // the shin's length, no damping
  const double h = 1e-3;
  const std::vector<double> angles = simulate(p, 0.5, 0.1, 3.0, h);
  double early = 0, late = 0;
  for (size_t k = 300; k < 1300; ++k) early = std::max(early, std::fabs(angles[k]));
  for (size_t k = angles.size() - 1000; k < angles.size(); ++k) late = std::max(late, std::fabs(angles[k]));
  EXPECT_NEAR(late, early, 0.02 * early);  // semi-implicit Euler does not gain or lose energy
  std::vector<double> crossings;
  for (size_t k = 300; k < angles.size(); ++k)
    if ((angles[k - 1] < 0) != (angles[k] < 0)) crossings.push_back(static_cast<double>(k) * h);
  ASSERT_GE(crossings.size(), 8u);
  const double measured = 2 * (crossings[7] - crossings[1]) / 6;
  EXPECT_NEAR(measured, 2 * M_PI * std::sqrt(p.length / 9.81), 0.01 * measured);
}

}  // namespace
}  // namespace sp
