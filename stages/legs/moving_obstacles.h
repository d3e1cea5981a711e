// The actors one actor must keep clear of (its `avoid`), as obstacles that move: at each frame
// of the actor's film their final outlines, from the motion the legs stage already made for them.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/motion_file.h"
#include "motion/collision_world.h"

namespace sp {

// An actor planned before the one that avoids it: its puppet and final motion.
struct AvoidedActor {
  std::string name;
  Puppet puppet;
  MotionActor motion;
};

class MovingObstacles {
 public:
  // For `puppet` at the frame times `times` (s), among `others`.
  MovingObstacles(const Puppet& puppet, std::vector<AvoidedActor> others, std::vector<double> times);

  // A lower bound on the distance from the puppet at q (facing `facing`) to every other actor at
  // frame `frame`; negative when they touch.
  double clearance(long frame, const Configuration& q, int facing);
  // The other actor the puppet at q touches at frame `frame`, if any (exact).
  std::optional<std::string> touching(long frame, const Configuration& q, int facing);
  // The frame times.
  const std::vector<double>& times() const { return times_; }

 private:
  // The world of frame `frame` for the puppet facing `facing` (built on first use).
  const CollisionWorld& worldAt(long frame, int facing);

  Puppet puppet_;
  std::vector<AvoidedActor> others_;
  std::vector<Kinematics> otherKinematics_;
  std::vector<double> times_;
  std::map<std::pair<long, int>, std::unique_ptr<CollisionWorld>> worlds_;
};

}  // namespace sp
