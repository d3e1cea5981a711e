// The geometry of a foot on the ground (issue 13): the sole of a shin part and the two-link
// reach that puts a sole point on a world point with the knee bent forwards.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "pipeline/scene_model.h"

namespace sp {

// The sole of a shin part, in the shin's frame: its two lowest outline points.
struct Sole {
  Eigen::Vector2d heel{0, 0}, toe{0, 0};
};

// The heel (rear) and toe (front) of `shin`'s outline: the lowest points, within 1 mm.
Sole soleOfShin(const Joint& shin);

// World angles of a thigh and its shin (0 hangs straight down, counter-clockwise positive).
struct LegReach {
  double thigh = 0, shin = 0;
  bool reached = true;  // false when the point is out of the leg's reach (the leg points at it)
};

// The world angles that put `pointInShin` (shin frame, from the knee) on `target`, the hip at
// `hip` and the knee at `kneeInThigh` (thigh frame, from the hip). Of the two knee positions it
// takes one whose knee angle (shin relative to thigh) stays at most `kneeMax` (the knee bends
// forwards): the straighter, or with `kneeHint`, the one whose knee angle is nearer to it.
LegReach reachPoint(const Eigen::Vector2d& hip, const Eigen::Vector2d& kneeInThigh, const Eigen::Vector2d& pointInShin,
                    const Eigen::Vector2d& target, double kneeMax = 0.1,
                    std::optional<double> kneeHint = std::nullopt);

// The world position of `pointInShin` with the leg at world angles (thigh, shin).
Eigen::Vector2d solePointWorld(const Eigen::Vector2d& hip, const Eigen::Vector2d& kneeInThigh,
                               const Eigen::Vector2d& pointInShin, double thigh, double shin);

}  // namespace sp
