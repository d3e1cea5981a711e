// Local retiming (stages/secondary/frame_retiming.h) and local repair (path_repair.h). A duck under a low box, as a path of three
// straight moves (down, along, up). Sampled evenly at a few frames, the straight motion from a
// frame before a corner to one after it cuts the corner and lifts the hat into the box; retimed,
// the frames crowd into the corners and every motion between them is valid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "../test_support.h"
#include "motion/collision_world.h"
#include "motion/configuration_validator.h"
#include "pipeline/kinematics.h"
#include "stages/secondary/corner_snapping.h"
#include "stages/secondary/frame_retiming.h"
#include "stages/secondary/motion_check.h"
#include "stages/secondary/path_repair.h"
#include "stages/secondary/path_timing.h"

namespace sp {
namespace {

// The scholar under a box hanging in the air (x 1.0 .. 1.6), with no ground: the legs hang free.
class DuckUnderABox : public ::testing::Test {
 protected:
  DuckUnderABox()
      : puppet_(sp::testing::shippedScene("pocket").actors[0].puppet),
        world_({{"box", Polygon{{1.0, 0.9}, {1.6, 0.9}, {1.6, 1.5}, {1.0, 1.5}}}}, puppet_),
        validator_(world_, Eigen::Vector2d(3.2, 1.8)),
        interpolator_(puppet_) {
    // The pelvis height at which the standing scholar's hat first touches the box's underside.
    double free = 0.1, touching = 0.9;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (free + touching);
      (validator_.valid(at(1.3, mid)) ? free : touching) = mid;
    }
    low_ = touching - 0.05;
    high_ = touching + 0.15;
  }

  static constexpr double kStairsX = 0.9, kStairsWidth = 0.03;  // the hat's brim 1 cm short of the box

  Configuration at(double x, double y) const { return restConfiguration(puppet_, x, y); }
  // Down a staircase of small steps (as a planner's path zigzags) just before the box, along under
  // it, then up past its far edge and on.
  std::vector<Configuration> duck(double x0 = kStairsX, double width = kStairsWidth) const {
    std::vector<Configuration> path{at(0.6, high_), at(x0, high_)};
    const double drop = (high_ - low_) / 4;
    for (int step = 1; step <= 4; ++step) {
      path.push_back(at(x0 + width * (step - 1) / 3, high_ - step * drop));
      if (step < 4) path.push_back(at(x0 + width * step / 3, high_ - step * drop));
    }
    for (Configuration q : {at(1.8, low_), at(1.8, high_), at(2.0, high_)}) path.push_back(q);
    return path;
  }
  // Frames evenly spaced along `path` (linear progress), the first and last at its ends.
  static std::vector<double> evenMeasures(const ArcLengthPath& path, int frames) {
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) times.push_back(static_cast<double>(i) / (frames - 1));
    return phaseMeasures(path, 0.0, 1.0, times, Easing::kLinear);
  }
  std::vector<Configuration> posesAt(const ArcLengthPath& path, const std::vector<double>& measures) const {
    std::vector<Configuration> poses;
    for (double s : measures) poses.push_back(path.at(s));
    return poses;
  }

  Puppet puppet_;
  CollisionWorld world_;
  ConfigurationValidator validator_;
  PoseInterpolator interpolator_;
  double low_ = 0, high_ = 0;
};

TEST_F(DuckUnderABox, CheckedPosesAreTheMotionChecksOwnAndAllValid) {
  const std::vector<Configuration> path = duck();
  ASSERT_FALSE(firstMotionFault(validator_, interpolator_, path));
  auto dense = checkedPosesAlong(path, validator_, interpolator_, kMotionResolution);
  ASSERT_TRUE(dense);
  size_t expected = 1;
  for (size_t i = 1; i < path.size(); ++i) expected += motionCheckSteps(interpolator_, path[i - 1], path[i]);
  EXPECT_EQ(dense->size(), expected);
  EXPECT_EQ(dense->front(), path.front());
  EXPECT_EQ(dense->back(), path.back());
  for (size_t i = 0; i < dense->size(); ++i) {
    EXPECT_TRUE(validator_.valid((*dense)[i])) << i;
    if (i > 0) {
      EXPECT_LE(interpolator_.distance((*dense)[i - 1], (*dense)[i]), kMotionResolution * (1 + 1e-9)) << i;
    }
  }
  // A path that walks into the box has no such poses.
  EXPECT_FALSE(checkedPosesAlong({at(0.6, low_), at(1.3, high_)}, validator_, interpolator_, kMotionResolution));
}

TEST_F(DuckUnderABox, RetimedFramesCrowdIntoTheCornersAndEveryMotionIsValid) {
  auto dense = checkedPosesAlong(duck(), validator_, interpolator_, kMotionResolution);
  ASSERT_TRUE(dense);
  const ArcLengthPath path(*dense, interpolator_);
  std::vector<double> even = evenMeasures(path, 6);
  std::vector<double> snapped = even;
  snapFramesToCorners(path, validator_, interpolator_, snapped);
  ASSERT_TRUE(firstMotionFault(validator_, interpolator_, posesAt(path, snapped)))
      << "the evenly timed frames should cut a corner into the box";

  auto retimed = retimeFrames(path, validator_, interpolator_, even);
  ASSERT_TRUE(retimed);
  ASSERT_EQ(retimed->size(), even.size());
  EXPECT_EQ(retimed->front(), 0.0);
  EXPECT_EQ(retimed->back(), path.length());
  for (size_t i = 1; i < retimed->size(); ++i) EXPECT_GE((*retimed)[i], (*retimed)[i - 1]) << i;
  auto fault = firstMotionFault(validator_, interpolator_, posesAt(path, *retimed));
  EXPECT_FALSE(fault) << "frame " << fault->frame << ": " << fault->why;
  // The frames slow down where the staircase meets the floor under the box (the step between the
  // frames around it is shorter than an even one) and make the time up elsewhere.
  const double stairsEnd = kStairsX - 0.6 + (high_ - low_) + kStairsWidth, evenStep = even[1] - even[0];
  double stepThere = 0, longest = 0;
  for (size_t i = 1; i < retimed->size(); ++i) {
    const double step = (*retimed)[i] - (*retimed)[i - 1];
    if ((*retimed)[i - 1] <= stairsEnd && stairsEnd <= (*retimed)[i]) stepThere = step;
    longest = std::max(longest, step);
  }
  EXPECT_LT(stepThere, 0.75 * evenStep);
  EXPECT_GT(longest, evenStep);
}

TEST_F(DuckUnderABox, TooFewFramesToFollowThePathGiveNothing) {
  auto dense = checkedPosesAlong(duck(), validator_, interpolator_, kMotionResolution);
  ASSERT_TRUE(dense);
  const ArcLengthPath path(*dense, interpolator_);
  // Three frames: whatever the middle one, one of the two motions cuts under the box's edge.
  EXPECT_FALSE(retimeFrames(path, validator_, interpolator_, evenMeasures(path, 3), 12));
}

TEST_F(DuckUnderABox, FramesThatAreAlreadyValidStayWhereTheyAre) {
  // Along under the box only: no corner to cut.
  auto dense = checkedPosesAlong({at(0.6, low_), at(2.0, low_)}, validator_, interpolator_, kMotionResolution);
  ASSERT_TRUE(dense);
  const ArcLengthPath path(*dense, interpolator_);
  const std::vector<double> even = evenMeasures(path, 10);
  auto retimed = retimeFrames(path, validator_, interpolator_, even);
  ASSERT_TRUE(retimed);
  EXPECT_EQ(*retimed, even);
}

}  // namespace
}  // namespace sp

namespace sp {
namespace {

// A planner path checked more coarsely than the motion check: a thin spike of rock hangs just
// into the way of the hat, between two of the coarse check's poses.
class SpikeOverTheWay : public ::testing::Test {
 protected:
  SpikeOverTheWay()
      : puppet_(sp::testing::shippedScene("pocket").actors[0].puppet),
        interpolator_(puppet_) {
    // Where the standing hat's top is at pelvis height 0.5 (the spike's tip goes 3 mm below it).
    CollisionWorld probeWorld({{"bar", Polygon{{1.2, 0.9}, {1.4, 0.9}, {1.4, 1.5}, {1.2, 1.5}}}}, puppet_);
    ConfigurationValidator probe(probeWorld, Eigen::Vector2d(3.2, 1.8));
    double free = 0.1, touching = 0.9;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (free + touching);
      (probe.valid(restConfiguration(puppet_, 1.3, mid)) ? free : touching) = mid;
    }
    const double tip = 0.9 - (touching - 0.5) - 0.003;
    world_ = std::make_unique<CollisionWorld>(
        std::vector<std::pair<std::string, Polygon>>{{"spike", Polygon{{1.298, 1.5}, {1.3, tip}, {1.302, 1.5}}}}, puppet_);
    validator_ = std::make_unique<ConfigurationValidator>(*world_, Eigen::Vector2d(3.2, 1.8));
  }

  Puppet puppet_;
  PoseInterpolator interpolator_;
  std::unique_ptr<CollisionWorld> world_;
  std::unique_ptr<ConfigurationValidator> validator_;
};

TEST_F(SpikeOverTheWay, TheTouchingStretchIsReplacedByAValidDetour) {
  const std::vector<Configuration> path{restConfiguration(puppet_, 0.8, 0.5), restConfiguration(puppet_, 1.8, 0.5)};
  // Checked every 0.2 (at x = 1.0, 1.2, ...) it misses the spike, which only the hat at x 1.28..1.32 meets.
  ASSERT_FALSE(firstMotionFault(*validator_, interpolator_, path, 0.2)) << "a coarse check misses the spike";
  ASSERT_TRUE(firstMotionFault(*validator_, interpolator_, path)) << "the motion check finds it";

  auto repaired = repairPath(path, *validator_, interpolator_, 7, kMotionResolution);
  ASSERT_TRUE(repaired);
  EXPECT_GT(repaired->size(), path.size());
  EXPECT_EQ(repaired->front(), path.front());
  EXPECT_EQ(repaired->back(), path.back());
  auto fault = firstMotionFault(*validator_, interpolator_, *repaired);
  EXPECT_FALSE(fault) << "motion to pose " << fault->frame << ": " << fault->why;
  // The detour stays near the path (no wild excursion of the pelvis).
  for (const Configuration& q : *repaired) EXPECT_LT(std::fabs(q[1] - 0.5), 0.03);
  // Deterministic.
  EXPECT_EQ(*repairPath(path, *validator_, interpolator_, 7, kMotionResolution), *repaired);
  // A valid path is returned as it is.
  const std::vector<Configuration> clear{restConfiguration(puppet_, 0.2, 0.5), restConfiguration(puppet_, 0.8, 0.5)};
  EXPECT_EQ(*repairPath(clear, *validator_, interpolator_, 7, kMotionResolution), clear);
}

TEST_F(SpikeOverTheWay, AWayThatIsShutGivesNothing) {
  CollisionWorld wall({{"wall", Polygon{{1.25, 0.0}, {1.35, 0.0}, {1.35, 1.8}, {1.25, 1.8}}}}, puppet_);
  ConfigurationValidator validator(wall, Eigen::Vector2d(3.2, 1.8));
  const std::vector<Configuration> path{restConfiguration(puppet_, 0.8, 0.5), restConfiguration(puppet_, 1.8, 0.5)};
  EXPECT_FALSE(repairPath(path, validator, interpolator_, 7, kMotionResolution, 300));
}

}  // namespace
}  // namespace sp
