#include "stages/legs/foot_contact.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sp {

namespace {

Eigen::Vector2d rotated(const Eigen::Vector2d& v, double angle) { return Eigen::Rotation2Dd(angle) * v; }
double directionOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

}  // namespace

Sole soleOfShin(const Joint& shin) {
  const Polygon& outline = shin.part.outline;
  Sole sole;
  if (outline.empty()) return sole;
  double lowest = outline.front().y();
  for (const Eigen::Vector2d& p : outline) lowest = std::min(lowest, p.y());
  bool first = true;
  for (const Eigen::Vector2d& p : outline) {
    if (p.y() > lowest + 1e-3) continue;
    if (first || p.x() < sole.heel.x()) sole.heel = p;
    if (first || p.x() > sole.toe.x()) sole.toe = p;
    first = false;
  }
  return sole;
}

double holdReach(const Joint& shin) {
  const Sole sole = soleOfShin(shin);
  const double a = shin.pivot.norm(), b = (0.5 * (sole.heel + sole.toe)).norm();
  return std::sqrt(a * a + b * b + 2 * a * b * std::cos(kHoldBend)) - kReachMargin;
}

double foldReach(const Joint& shin) {
  const Sole sole = soleOfShin(shin);
  const Eigen::Vector2d middle = 0.5 * (sole.heel + sole.toe);
  const double a = shin.pivot.norm(), b = middle.norm();
  const double bend = M_PI + shin.minAngle + kFoldMargin;  // the knee's inner angle there
  const double gamma = std::atan2(middle.x(), -middle.y());  // the sole middle's offset from the shin's axis
  const double inner = std::clamp(bend + gamma, 0.0, M_PI);
  return std::sqrt(a * a + b * b - 2 * a * b * std::cos(inner));
}

LegReach reachPoint(const Eigen::Vector2d& hip, const Eigen::Vector2d& kneeInThigh, const Eigen::Vector2d& pointInShin,
                    const Eigen::Vector2d& target) {
  const double l1 = kneeInThigh.norm(), l2 = pointInShin.norm();
  Eigen::Vector2d toTarget = target - hip;
  double d = toTarget.norm();
  bool reached = true;
  const double longest = l1 + l2 - 1e-9, shortest = std::fabs(l1 - l2) + 1e-9;
  if (d > longest) reached = false, d = longest;
  if (d < shortest) d = shortest;
  const double pointing = d > 1e-12 ? directionOf(toTarget) : -M_PI / 2;
  const double atHip = std::acos(std::clamp((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1.0, 1.0));
  const Eigen::Vector2d reachedPoint = hip + d * Eigen::Vector2d(std::cos(pointing), std::sin(pointing));
  // The knee-forward branch: the knee on the counter-clockwise side of the line from hip to
  // target (ahead of a leg that hangs down), the knee angle at most its value at full stretch.
  // The two branches meet at full stretch, so staying on this one is continuous wherever the
  // target moves.
  const double kneeDirection = pointing + atHip;
  const Eigen::Vector2d knee = hip + l1 * Eigen::Vector2d(std::cos(kneeDirection), std::sin(kneeDirection));
  LegReach r;
  r.reached = reached;
  r.thigh = kneeDirection - directionOf(kneeInThigh);
  r.shin = r.thigh + std::remainder(directionOf(reachedPoint - knee) - directionOf(pointInShin) - r.thigh, 2 * M_PI);
  return r;
}

Eigen::Vector2d solePointWorld(const Eigen::Vector2d& hip, const Eigen::Vector2d& kneeInThigh,
                               const Eigen::Vector2d& pointInShin, double thigh, double shin) {
  return hip + rotated(kneeInThigh, thigh) + rotated(pointInShin, shin);
}

}  // namespace sp
