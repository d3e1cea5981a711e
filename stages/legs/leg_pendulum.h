// The simple pendulum of one leg segment (paper section 5.1). Angles are world angles: 0 hangs
// straight down from the pivot, positive turns counter-clockwise (the bob towards +x).
#pragma once

#include <Eigen/Core>

#include "pipeline/scene_model.h"

namespace sp {

// Standard gravity in the screen plane (y up), m/s^2.
inline const Eigen::Vector2d kGravity{0.0, -9.81};

// A pendulum's angle and angular velocity.
struct PendulumState {
  double angle = 0;     // rad, world
  double velocity = 0;  // rad/s
};

// The pivot's acceleration that makes it travel `displacement` over `dt` when it starts the
// step with `velocity`: equation (1), delta s = v dt + a dt^2 / 2, solved for a.
Eigen::Vector2d pivotAcceleration(const Eigen::Vector2d& displacement, const Eigen::Vector2d& velocity, double dt);

// Angular acceleration of a pendulum at `angle` whose pivot accelerates by `pivotAccel`:
// the tangential part a_T of gravity plus the inertial pull -a, over r (equation (2)).
double pendulumAngularAcceleration(double angle, const Eigen::Vector2d& pivotAccel, const Pendulum& pendulum,
                                   const Eigen::Vector2d& gravity = kGravity);

// Advances a pendulum by one step dt, its pivot having moved by `displacement` and started the
// step with `velocity`. Semi-implicit Euler with the damping taken implicitly (stable).
PendulumState legPendulumStep(const PendulumState& state, const Eigen::Vector2d& displacement,
                              const Eigen::Vector2d& velocity, double dt, const Pendulum& pendulum,
                              const Eigen::Vector2d& gravity = kGravity);

// A soft joint limit: over the last `softZone` rad of [minAngle, maxAngle] (never more than
// half way to `rest`) a critically damped spring of `stiffness` (1/s^2) pushes the pendulum
// back, relative to its parent at `base` moving at `baseVelocity`, over one step `dt`; so a
// swing is turned, not stopped.
void applySoftLimit(PendulumState& state, double base, double baseVelocity, double minAngle, double maxAngle,
                    double rest, double softZone, double stiffness, double dt);

}  // namespace sp
