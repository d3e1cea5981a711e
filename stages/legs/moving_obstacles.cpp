#include "stages/legs/moving_obstacles.h"

#include <algorithm>

namespace sp {

MovingObstacles::MovingObstacles(const Puppet& puppet, std::vector<AvoidedActor> others, std::vector<double> times)
    : puppet_(puppet), others_(std::move(others)), times_(std::move(times)) {
  for (const AvoidedActor& other : others_) otherKinematics_.emplace_back(other.puppet);
}

const CollisionWorld& MovingObstacles::worldAt(long frame, int facing) {
  const std::pair<long, int> key{frame, facing < 0 ? -1 : 1};
  auto it = worlds_.find(key);
  if (it != worlds_.end()) return *it->second;
  std::vector<std::pair<std::string, Polygon>> obstacles;
  const double t = times_[static_cast<size_t>(frame)];
  for (size_t o = 0; o < others_.size(); ++o) {
    int otherFacing = 1;
    const Configuration q = others_[o].motion.poseAt(t, &otherFacing);
    for (Polygon& outline : otherKinematics_[o].worldOutlines(q, otherFacing))
      obstacles.emplace_back(others_[o].name, std::move(outline));
  }
  auto world = std::make_unique<CollisionWorld>(obstacles, puppet_, key.second);
  return *worlds_.emplace(key, std::move(world)).first->second;
}

double MovingObstacles::clearance(long frame, const Configuration& q, int facing) {
  const CollisionWorld& world = worldAt(frame, facing);
  const auto frames = world.partFrames(q);
  double least = 1e9;
  for (size_t j = 0; j < world.partCount(); ++j) least = std::min(least, world.partClearance(j, frames[j]));
  return least;
}

std::optional<std::string> MovingObstacles::touching(long frame, const Configuration& q, int facing) {
  auto contact = worldAt(frame, facing).firstContact(q);
  if (!contact) return std::nullopt;
  return contact->obstacleName;
}

}  // namespace sp
