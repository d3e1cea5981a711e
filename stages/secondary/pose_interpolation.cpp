#include "stages/secondary/pose_interpolation.h"

#include <cmath>

namespace sp {

PoseInterpolator::PoseInterpolator(const Puppet& puppet) {
  for (auto& joint : puppet.joints) {
    auto i = static_cast<size_t>(configIndexOfJoint(joint.id));
    low_[i] = joint.minAngle;
    high_[i] = joint.maxAngle;
    wraps_[i] = joint.maxAngle - joint.minAngle >= 2 * M_PI;
  }
}

double PoseInterpolator::delta(const Configuration& a, const Configuration& b, int i) const {
  auto k = static_cast<size_t>(i);
  double d = b[k] - a[k];
  return wraps_[k] ? std::remainder(d, 2 * M_PI) : d;
}

Configuration PoseInterpolator::interpolate(const Configuration& a, const Configuration& b, double s) const {
  if (s <= 0) return a;
  if (s >= 1) return b;
  Configuration q{};
  for (int i = 0; i < kDof; ++i) {
    auto k = static_cast<size_t>(i);
    double v = a[k] + s * delta(a, b, i);
    if (wraps_[k]) {  // back into the joint's range after crossing the seam
      while (v > high_[k]) v -= 2 * M_PI;
      while (v < low_[k]) v += 2 * M_PI;
    }
    q[k] = v;
  }
  return q;
}

double PoseInterpolator::distance(const Configuration& a, const Configuration& b) const {
  double s = 0;
  for (int i = 0; i < kDof; ++i) {
    double d = delta(a, b, i);
    s += d * d;
  }
  return std::sqrt(s);
}

}  // namespace sp
