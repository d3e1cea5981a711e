#include "motion/swing_pattern.h"

#include <algorithm>
#include <cmath>

namespace sp {

SwingPattern::SwingPattern(std::vector<SwingDims> groups, double stride)
    : groups_(std::move(groups)), stride_(stride) {}

SwingPattern SwingPattern::fromScene(const MotionPattern& pattern) {
  if (!pattern.enabled) return {};
  std::vector<SwingDims> groups;
  for (auto& g : pattern.groups) {
    SwingDims d;
    for (int joint : g.joints) d.dims.push_back(configIndexOfJoint(joint));
    d.limits = g.limits;
    d.startForward = g.startForward;
    if (!d.dims.empty() && d.limits.size() == d.dims.size()) groups.push_back(std::move(d));
  }
  return SwingPattern(std::move(groups), pattern.stride);
}

SwingState SwingPattern::initialState() const {
  SwingState s = 0;
  for (size_t g = 0; g < groups_.size(); ++g)
    if (groups_[g].startForward) s |= (1u << g);
  return s;
}

double SwingPattern::rate(size_t group) const {
  auto [lo, hi] = groups_[group].limits[0];
  return 2.0 * (hi - lo) / stride_;  // 4 x amplitude, amplitude = (hi - lo) / 2
}

SwingState SwingPattern::turned(const double* values, SwingState state) const {
  for (size_t g = 0; g < groups_.size(); ++g) {
    auto [lo, hi] = groups_[g].limits[0];
    double lead = values[groups_[g].dims[0]];
    const SwingState bit = 1u << g;
    if ((state & bit) && lead >= hi) state &= ~bit;        // rule 1: reached the upper limit
    else if (!(state & bit) && lead <= lo) state |= bit;  // rule 2: reached the lower limit
  }
  return state;
}

void SwingPattern::follow(const double* from, double* to, SwingState& state) const {
  const double moved = std::hypot(to[0] - from[0], to[1] - from[1]);
  for (size_t g = 0; g < groups_.size(); ++g) {
    const SwingDims& group = groups_[g];
    const SwingState bit = 1u << g;
    auto [lo, hi] = group.limits[0];
    const int lead = group.dims[0];
    double start = from[lead];
    double travel = rate(g) * moved;
    bool forward = state & bit;
    // Outside the range (a node the pattern did not set): head back into it.
    if (start > hi) forward = false;
    if (start < lo) forward = true;
    double value = start + (forward ? travel : -travel);
    bool wasInside = start >= lo && start <= hi;
    if (wasInside) {  // reflect at the limits so the swing keeps its pace
      for (int bounce = 0; bounce < 8 && (value > hi || value < lo); ++bounce) {
        if (value > hi) { value = 2 * hi - value; forward = false; }
        if (value < lo) { value = 2 * lo - value; forward = true; }
      }
      value = std::clamp(value, lo, hi);
    }
    if (value >= hi) forward = false;
    if (value <= lo) forward = true;
    to[lead] = value;
    state = forward ? (state | bit) : (state & ~bit);
    // The other dims of the group follow the leader's position within its range.
    double share = hi > lo ? std::clamp((value - lo) / (hi - lo), 0.0, 1.0) : 0.5;
    for (size_t k = 1; k < group.dims.size(); ++k) {
      auto [l, h] = group.limits[k];
      to[group.dims[k]] = l + share * (h - l);
    }
  }
}

}  // namespace sp
