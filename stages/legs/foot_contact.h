// The geometry of a foot on the ground (issue 13): the sole of a shin part and the two-link
// reach that puts a sole point on a world point with the knee bent forwards.
#pragma once

#include <Eigen/Core>
#include <cmath>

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

// The least knee bend of a leg that holds or lands its foot: at full stretch the knee's angle
// turns infinitely fast with the hip's distance (a kink of the leg as the foot lands or lets go).
inline constexpr double kHoldBend = 20 * M_PI / 180;
// The margin short of that reach at which a planted foot lets go.
inline constexpr double kReachMargin = 0.002;  // m

// How far from the hip `shin`'s sole middle may be with the knee bent by kHoldBend, less the
// margin: the reach over which a planted foot holds.
double holdReach(const Joint& shin);

// A planted knee lets go this far short of its stop (nearer, the stop would drag the foot).
inline constexpr double kFoldMargin = 10 * M_PI / 180;  // rad

// The nearest `shin`'s sole middle may come to the hip with the knee folded to kFoldMargin short
// of its stop: the reach of a leg folded as far as a planted foot holds.
double foldReach(const Joint& shin);

// The world angles that put `pointInShin` (shin frame, from the knee) on `target`, the hip at
// `hip` and the knee at `kneeInThigh` (thigh frame, from the hip). Of the two knee positions it
// always takes the one with the knee forwards (bent the way a knee bends): the two meet at full
// stretch, so the choice never flips as the target moves (a flip is a jump of the whole leg).
LegReach reachPoint(const Eigen::Vector2d& hip, const Eigen::Vector2d& kneeInThigh, const Eigen::Vector2d& pointInShin,
                    const Eigen::Vector2d& target);

// The world position of `pointInShin` with the leg at world angles (thigh, shin).
Eigen::Vector2d solePointWorld(const Eigen::Vector2d& hip, const Eigen::Vector2d& kneeInThigh,
                               const Eigen::Vector2d& pointInShin, double thigh, double shin);

}  // namespace sp
