#include "stages/legs/leg_pendulum.h"

#include <algorithm>
#include <cmath>

namespace sp {

Eigen::Vector2d pivotAcceleration(const Eigen::Vector2d& displacement, const Eigen::Vector2d& velocity, double dt) {
  return 2.0 * (displacement - velocity * dt) / (dt * dt);
}

double pendulumAngularAcceleration(double angle, const Eigen::Vector2d& pivotAccel, const Pendulum& pendulum,
                                   const Eigen::Vector2d& gravity) {
  // In the pivot's frame the bob feels gravity and the inertial acceleration -a.
  const Eigen::Vector2d felt = gravity - pivotAccel;
  const Eigen::Vector2d tangent(std::cos(angle), std::sin(angle));  // d(bob direction)/d(angle)
  const double tangential = felt.dot(tangent);                      // a_T
  return tangential / pendulum.length;                              // alpha = a_T / r
}

PendulumState legPendulumStep(const PendulumState& state, const Eigen::Vector2d& displacement,
                              const Eigen::Vector2d& velocity, double dt, const Pendulum& pendulum,
                              const Eigen::Vector2d& gravity) {
  const Eigen::Vector2d accel = pivotAcceleration(displacement, velocity, dt);
  const double alpha = pendulumAngularAcceleration(state.angle, accel, pendulum, gravity);
  PendulumState next;
  next.velocity = (state.velocity + dt * alpha) / (1.0 + dt * pendulum.damping);
  next.angle = state.angle + dt * next.velocity;
  return next;
}

void applySoftLimit(PendulumState& s, double base, double baseVelocity, double minAngle, double maxAngle,
                    double rest, double softZone, double stiffness, double dt) {
  const double zoneMax = std::min(softZone, 0.5 * std::max(0.0, maxAngle - rest));
  const double zoneMin = std::min(softZone, 0.5 * std::max(0.0, rest - minAngle));
  const double rel = s.angle - base, relVelocity = s.velocity - baseVelocity;
  double depth = 0;
  if (rel > maxAngle - zoneMax) depth = rel - (maxAngle - zoneMax);
  if (rel < minAngle + zoneMin) depth = rel - (minAngle + zoneMin);
  if (depth == 0) return;
  const double c = 2 * std::sqrt(stiffness);
  const double push = -stiffness * depth - (depth * relVelocity > 0 ? c * relVelocity : 0.0);
  s.velocity += push * dt;
  s.angle += push * dt * dt;
}

}  // namespace sp
