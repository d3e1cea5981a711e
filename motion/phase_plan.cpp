#include "motion/phase_plan.h"

#include <cmath>

namespace sp {

long PhasePlan::iterations() const {
  long n = 0;
  for (auto& a : attempts) n += a.iterations;
  return n;
}

long PhasePlan::collisionChecks() const {
  long n = 0;
  for (auto& a : attempts) n += a.collisionChecks;
  return n;
}

double PhasePlan::seconds() const {
  double s = 0;
  for (auto& a : attempts) s += a.seconds;
  return s;
}

double configurationPathLength(const std::vector<Waypoint>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    double s = 0;
    for (int k = 0; k < kDof; ++k) {
      double d = path[i].q[static_cast<size_t>(k)] - path[i - 1].q[static_cast<size_t>(k)];
      s += d * d;
    }
    length += std::sqrt(s);
  }
  return length;
}

double pelvisPathLength(const std::vector<Waypoint>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i)
    length += std::hypot(path[i].q[0] - path[i - 1].q[0], path[i].q[1] - path[i - 1].q[1]);
  return length;
}

}  // namespace sp
