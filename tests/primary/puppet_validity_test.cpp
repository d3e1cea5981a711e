// PuppetValidity answers as OMPL's DiscreteMotionValidator over ConfigurationValidator::valid, with
// the same check count, on the shipped scenes; and the exact triangle test behind contacts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "motion/configuration_bounds.h"
#include "stages/primary/phase_planner.h"
#include "stages/primary/puppet_validity.h"
#include "test_scenes.h"

namespace sp {
namespace {

namespace ob = ompl::base;
using sp::testing::shippedScene;

// The planners' rule for the states checked on a motion: one every `resolution` of workspace travel.
class ReachSpace : public ob::RealVectorStateSpace {
 public:
  ReachSpace(const Puppet& puppet, double resolution)
      : ob::RealVectorStateSpace(kDof), reach_(puppet), resolution_(resolution) {}
  unsigned int validSegmentCount(const ob::State* s1, const ob::State* s2) const override {
    const double* a = s1->as<StateType>()->values;
    const double* b = s2->as<StateType>()->values;
    return static_cast<unsigned>(std::max(1.0, std::ceil(reach_.bound(a, b) / resolution_)));
  }

 private:
  WorkspaceReach reach_;
  double resolution_;
};

void expectSameAsDiscrete(const std::string& name) {
  Scene scene = shippedScene(name);
  const Actor& actor = scene.actors[0];
  CollisionWorld world(scene, actor.layer, actor.puppet);
  ConfigurationValidator validator(world, scene.screen.size);
  auto space = std::make_shared<ReachSpace>(world.kinematics().puppet(), 0.01);
  space->setBounds(configurationBounds(validator));
  space->setup();

  // Reference: OMPL's validator over a counting checker.
  auto reference = std::make_shared<ob::SpaceInformation>(space);
  long referenceChecks = 0;
  reference->setStateValidityChecker([&](const ob::State* s) {
    ++referenceChecks;
    Configuration q{};
    for (int i = 0; i < kDof; ++i) q[static_cast<size_t>(i)] = s->as<ob::RealVectorStateSpace::StateType>()->values[i];
    return validator.valid(q);
  });
  reference->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(reference));
  reference->setup();
  auto ours = std::make_shared<ob::SpaceInformation>(space);
  auto validity = usePuppetValidity(ours, validator);
  validity->testLast({configIndexOfJoint(3), configIndexOfJoint(4), configIndexOfJoint(5), configIndexOfJoint(6)});
  ours->setup();

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  auto bounds = configurationBounds(validator);
  ob::ScopedState<> from(space), to(space);
  auto randomState = [&](ob::ScopedState<>& s) {
    for (unsigned i = 0; i < kDof; ++i) s[i] = bounds.low[i] + unit(rng) * (bounds.high[i] - bounds.low[i]);
  };
  // Starts near the key frames' height, where the scenery is.
  auto validStart = [&] {
    do {
      randomState(from);
      from[1] = 0.45 + 0.35 * unit(rng);
    } while (!validator.valid(Configuration{from[0], from[1], from[2], from[3], from[4], from[5], from[6], from[7],
                                            from[8], from[9], from[10], from[11]}));
  };
  validStart();
  int valid = 0, invalid = 0;
  for (int k = 0; k < 4000; ++k) {
    // Steps of planner size and longer; pelvis moves, arms swing, everything else drifts.
    const double size = k % 3 == 0 ? 0.3 : 0.06;
    for (unsigned i = 0; i < kDof; ++i) {
      const double span = i < 2 ? size : size * 4;
      to[i] = std::clamp(from[i] + span * sym(rng), bounds.low[i], bounds.high[i]);
    }
    const long before = referenceChecks, oursBefore = validity->checks;
    const bool expected = reference->checkMotion(from.get(), to.get());
    const bool got = ours->checkMotion(from.get(), to.get());
    ASSERT_EQ(got, expected) << name << " motion " << k;
    ASSERT_EQ(validity->checks - oursBefore, referenceChecks - before) << name << " motion " << k;
    // Single states agree too.
    ASSERT_EQ(ours->isValid(to.get()), reference->isValid(to.get())) << name << " state " << k;
    if (got) {
      ++valid;
      from = to;  // walk on, as a tree grows from its new nodes
    } else {
      ++invalid;
      if (k % 5 == 0) validStart();
    }
  }
  // Both kinds were exercised, and the clearances saved work.
  EXPECT_GT(valid, 1000) << name;
  EXPECT_GT(invalid, 50) << name;
  EXPECT_GT(validity->partsCertified, validity->partTests) << name;
}

TEST(PuppetValidity, MotionsAnswerAndCountAsOmplsDiscreteMotionValidatorOnBridge) { expectSameAsDiscrete("bridge"); }
TEST(PuppetValidity, MotionsAnswerAndCountAsOmplsDiscreteMotionValidatorOnBoiler) { expectSameAsDiscrete("boiler"); }

TEST(TriangleSeparation, PositiveExactlyWhenDisjointAndBoundsTheDistance) {
  const Triangle2 a{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  const Triangle2 right{Eigen::Vector2d(1.5, 0), Eigen::Vector2d(2.5, 0), Eigen::Vector2d(1.5, 1)};
  EXPECT_NEAR(separation(a, right), 0.5, 1e-12);
  const Triangle2 overlapping{Eigen::Vector2d(0.2, 0.2), Eigen::Vector2d(1.2, 0.2), Eigen::Vector2d(0.2, 1.2)};
  EXPECT_LT(separation(a, overlapping), 0);
  // A corner 0.1 beyond the hypotenuse: the separation along its normal is the distance.
  const Triangle2 beyond{Eigen::Vector2d(0.5 + 0.1 / std::sqrt(2.0), 0.5 + 0.1 / std::sqrt(2.0)),
                         Eigen::Vector2d(2, 1), Eigen::Vector2d(1, 2)};
  EXPECT_NEAR(separation(a, beyond), 0.1, 1e-12);
}

TEST(TriangleSeparation, AnArmBesideTheBoilerRimDoesNotTouchIt) {
  // The boiler's rim triangle and a forearm triangle 2.6 mm from it (FCL alone reports a contact).
  Puppet puppet = shippedScene("boiler").actors[0].puppet;
  CollisionWorld world({{"rim", {{1.48, 0.72}, {1.51, 0.76}, {1.41, 0.76}}}}, puppet);
  EXPECT_FALSE(world.polygonContact({{1.514074, 0.807229}, {1.508606, 0.627134}, {1.524167, 0.587349}}));
  EXPECT_EQ(world.polygonContact({{1.500, 0.807229}, {1.500, 0.627134}, {1.524167, 0.587349}}).value_or(""), "rim");
}

}  // namespace
}  // namespace sp
