// The legs stage's one bisection: how far a pose may go from a free one towards a touching one.
#pragma once

namespace sp {

// The share between `free` (isFreeAt true there) and `touching` (false there) where the pose
// stops being free, bisected `steps` times: the free end of the last interval. Either end may
// be the larger.
template <typename IsFreeAt>
double lastFreeShare(double free, double touching, int steps, IsFreeAt isFreeAt) {
  for (int k = 0; k < steps; ++k) {
    const double mid = 0.5 * (free + touching);
    (isFreeAt(mid) ? free : touching) = mid;
  }
  return free;
}

}  // namespace sp
