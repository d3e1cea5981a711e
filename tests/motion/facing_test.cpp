// Facing (issue 13): how key frames resolve `auto`, and a left-facing collision world that
// answers exactly for the mirrored puppet.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motion/collision_world.h"
#include "motion/facing.h"
#include "tests/primary/test_scenes.h"

namespace sp {
namespace {

using sp::testing::shippedScene;

Actor actorWithKeys(const std::vector<std::pair<double, std::string>>& keys, const std::string& facing = "auto") {
  Actor a;
  a.facing = facing;
  double t = 0;
  for (auto& [x, f] : keys) {
    KeyFrame k;
    k.time = t++;
    k.q[0] = x;
    k.facing = f;
    a.keyframes.push_back(k);
  }
  return a;
}

TEST(Facing, AutoFacesTheTravelAndKeepsItThroughAPause) {
  // Right, pause, left, pause: the pause keeps the facing before it; the last keeps its own.
  Actor a = actorWithKeys({{0.5, ""}, {2.0, ""}, {2.0, ""}, {1.0, ""}, {1.0, ""}});
  EXPECT_EQ(keyFrameFacings(a), (std::vector<int>{1, 1, -1, -1, -1}));
  EXPECT_EQ(facingAtTime(a, keyFrameFacings(a), 1.5), 1);
  EXPECT_EQ(facingAtTime(a, keyFrameFacings(a), 2.0), -1);  // turns at the key frame that starts the walk back
  EXPECT_TRUE(anyFacingLeft(keyFrameFacings(a)));
}

TEST(Facing, AStandStillBeforeTheFirstTravelFacesThatTravel) {
  EXPECT_EQ(keyFrameFacings(actorWithKeys({{2.0, ""}, {2.0, ""}, {1.0, ""}})), (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(keyFrameFacings(actorWithKeys({{2.0, ""}, {2.0, ""}})), (std::vector<int>{1, 1}));  // no travel: right
}

TEST(Facing, KeyFrameAndActorWordsOverrideAuto) {
  // A key frame that says left faces left to the next one even walking right (backwards); the
  // next, auto again, faces its own travel (left), and the last says right.
  Actor a = actorWithKeys({{0.5, ""}, {2.0, "left"}, {2.5, ""}, {1.0, "right"}});
  EXPECT_EQ(keyFrameFacings(a), (std::vector<int>{1, -1, -1, 1}));
  Actor b = actorWithKeys({{0.5, ""}, {2.0, "auto"}, {1.0, ""}}, "right");
  EXPECT_EQ(keyFrameFacings(b), (std::vector<int>{1, -1, 1}));  // the actor's word where a key says none
}

TEST(FacingCollisionWorld, AnswersAsTheMirroredOutlinesAgainstTheSceneForRandomPoses) {
  const Scene scene = shippedScene("boiler");
  const Actor& actor = scene.actors[0];
  const CollisionWorld right(scene, actor.layer, actor.puppet);
  const CollisionWorld left(scene, actor.layer, actor.puppet, kFacingLeft);
  EXPECT_EQ(left.facing(), -1);
  const Kinematics kinematics(actor.puppet);
  std::mt19937 random(13);
  auto uniform = [&] { return static_cast<double>(random()) / 4294967296.0; };
  int touching = 0, differ = 0;
  for (int n = 0; n < 300; ++n) {
    Configuration q = restConfiguration(actor.puppet, 0.8 + 1.6 * uniform(), 0.35 + 0.6 * uniform());
    for (const Joint& j : actor.puppet.joints)
      if (j.id != 1) q[configIndexOfJoint(j.id)] = j.minAngle + (j.maxAngle - j.minAngle) * uniform();
    bool mirroredTouches = false;
    for (const Polygon& outline : kinematics.worldOutlines(q, kFacingLeft))
      if (!outline.empty() && right.polygonContact(outline)) mirroredTouches = true;
    EXPECT_EQ(left.touches(q), mirroredTouches) << "pose " << n;
    touching += mirroredTouches;
    differ += left.touches(q) != right.touches(q);
  }
  EXPECT_GT(touching, 10);  // the poses tested both answers
  EXPECT_GT(differ, 0);     // and the facing mattered for some
}

}  // namespace
}  // namespace sp
