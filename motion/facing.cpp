#include "motion/facing.h"

#include <cmath>

namespace sp {

namespace {

constexpr double kTravelEpsilon = 1e-3;  // m: a smaller change of x is no travel

// The facing a key frame asks for: 1, -1, or 0 for auto.
int askedFacing(const Actor& actor, const KeyFrame& key) {
  const std::string& word = key.facing.empty() ? actor.facing : key.facing;
  if (word == "left") return kFacingLeft;
  if (word == "right") return kFacingRight;
  return 0;
}

}  // namespace

std::vector<int> keyFrameFacings(const Actor& actor) {
  const size_t n = actor.keyframes.size();
  std::vector<double> x(n, 0);
  for (size_t k = 0; k < n; ++k) {
    const auto& value = actor.keyframes[k].q[0];
    x[k] = value ? *value : (k > 0 ? x[k - 1] : 0.0);
  }
  // The travel from each key frame to the next: 1, -1, or 0 where x stays.
  std::vector<int> travel(n, 0);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double dx = x[k + 1] - x[k];
    travel[k] = std::fabs(dx) > kTravelEpsilon ? (dx > 0 ? kFacingRight : kFacingLeft) : 0;
  }
  int firstTravel = kFacingRight;
  for (size_t k = 0; k + 1 < n; ++k)
    if (travel[k] != 0) {
      firstTravel = travel[k];
      break;
    }
  std::vector<int> facings(n, kFacingRight);
  int previous = 0;
  for (size_t k = 0; k < n; ++k) {
    int f = askedFacing(actor, actor.keyframes[k]);
    if (f == 0) {
      f = (k + 1 < n && travel[k] != 0) ? travel[k] : (previous != 0 ? previous : firstTravel);
    }
    facings[k] = f;
    previous = f;
  }
  return facings;
}

int facingAtTime(const Actor& actor, const std::vector<int>& keyFacings, double t) {
  int facing = keyFacings.empty() ? kFacingRight : keyFacings.front();
  for (size_t k = 0; k < actor.keyframes.size() && k < keyFacings.size(); ++k)
    if (actor.keyframes[k].time <= t + 1e-9) facing = keyFacings[k];
  return facing;
}

bool anyFacingLeft(const std::vector<int>& keyFacings) {
  for (int f : keyFacings)
    if (f == kFacingLeft) return true;
  return false;
}

std::string facingName(int facing) { return facing < 0 ? "left" : "right"; }

}  // namespace sp
