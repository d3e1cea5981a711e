// The paper's motion pattern as a state machine (section 4.2): each group (an arm) swings
// forward or back; its first dimension (the shoulder) moves by an amount proportional to the
// distance the body moved, turning at the group's limits; the others follow in proportion.
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

// One swinging group over configuration dimensions (not joint ids), so the same rules serve
// the 12-DOF puppet and the paper's 3-DOF free-flying robot.
struct SwingDims {
  std::vector<int> dims;                          // first one leads (the shoulder)
  std::vector<std::pair<double, double>> limits;  // swing range per dim
  bool startForward = true;
};

// Swing state of every group, bit g set = group g swings forward (increasing).
using SwingState = std::uint32_t;

class SwingPattern {
 public:
  SwingPattern() = default;
  // stride: body travel (dims 0 and 1) per full swing cycle.
  SwingPattern(std::vector<SwingDims> groups, double stride);
  // The puppet's pattern from the scene (joint ids mapped to configuration dims).
  static SwingPattern fromScene(const MotionPattern& pattern);

  bool empty() const { return groups_.empty() || stride_ <= 0; }
  const std::vector<SwingDims>& groups() const { return groups_; }
  // Body travel per full swing cycle.
  double stride() const { return stride_; }
  // State of the start nodes: each group's `startForward`.
  SwingState initialState() const;
  // Leading-dimension travel per unit of body travel (4 x amplitude per stride).
  double rate(size_t group) const;

  // Q_new': `to` with the group dims moved on from `from` along the swing, given the body
  // moved from from[0..1] to to[0..1]; `state` is updated by the two turning rules.
  void follow(const double* from, double* to, SwingState& state) const;
  // Applies only the turning rules to a state for a node whose values were not set by the
  // pattern (the swing turns when the leading dim sits at or past a limit).
  SwingState turned(const double* values, SwingState state) const;

 private:
  std::vector<SwingDims> groups_;
  double stride_ = 0;
};

}  // namespace sp
