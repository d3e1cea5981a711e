// The optics functions and the pose source, without GL.
#include <gtest/gtest.h>

#include "stages/render/pose_source.h"
#include "stages/render/render_stage.h"
#include "stages/render/shadow_optics.h"
#include "tests/render/render_test_support.h"

namespace sp {
namespace {

TEST(ShadowOptics, MagnificationAndPenumbraFollowTheLantern) {
  Lantern lantern;
  lantern.position = {1.6, 1.1};
  lantern.distance = 1.0;
  lantern.size = 0.12;
  EXPECT_DOUBLE_EQ(shadowMagnification(lantern, 0), 1.0);
  EXPECT_NEAR(shadowMagnification(lantern, 0.5), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(penumbraWidth(lantern, 0), 0.0);
  EXPECT_NEAR(penumbraWidth(lantern, 0.2), 0.12 * 0.2 / 0.8, 1e-12);
  Eigen::Vector2d p = screenFromLayer(lantern, 0.5, {2.1, 1.1});
  EXPECT_NEAR(p.x(), 2.6, 1e-12);
  EXPECT_NEAR(p.y(), 1.1, 1e-12);
  EXPECT_LT(layerSaturation(lantern, 0.4), layerSaturation(lantern, 0.1));
  EXPECT_DOUBLE_EQ(layerSaturation(lantern, 0), 1.0);
}

TEST(ShadowOptics, FlickerIsDeterministicBoundedAndSeeded) {
  Lantern lantern;
  lantern.flicker = 0.1;
  double lo = 2, hi = 0;
  for (long f = 0; f < 500; ++f) {
    double v = lanternIntensity(lantern, 25, f, 7);
    EXPECT_DOUBLE_EQ(v, lanternIntensity(lantern, 25, f, 7));
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_GE(lo, 0.9);
  EXPECT_LE(hi, 1.1);
  EXPECT_GT(hi - lo, 0.05) << "the flame should visibly breathe";
  EXPECT_NE(lanternIntensity(lantern, 25, 40, 7), lanternIntensity(lantern, 25, 40, 8));
  lantern.flicker = 0;
  EXPECT_DOUBLE_EQ(lanternIntensity(lantern, 25, 40, 7), 1.0);
}

TEST(PoseSource, InterpolatesKeyFramesAtTheFrameRate) {
  Scene scene = test::smallBridge(320, 180, 2.0);
  ASSERT_EQ(scene.actors.size(), 1u);
  Actor& actor = scene.actors[0];
  ASSERT_EQ(actor.keyframes.size(), 2u);
  actor.keyframes[1].q[configIndexOfJoint(3)] = 0.4;  // the near arm turns; free in the first
  auto frames = poseSource(scene);
  ASSERT_EQ(frames.size(), 51u);  // 2 s at 25 fps, both ends
  double x0 = *actor.keyframes[0].q[0], x1 = *actor.keyframes[1].q[0];
  EXPECT_NEAR(frames[25].actors[0][0], (x0 + x1) / 2, 1e-12);
  EXPECT_NEAR(frames[50].actors[0][0], x1, 1e-12);
  double rest = actor.puppet.joint(3).rest;
  EXPECT_NEAR(frames[0].actors[0][configIndexOfJoint(3)], rest, 1e-12);
  EXPECT_NEAR(frames[25].actors[0][configIndexOfJoint(3)], (rest + 0.4) / 2, 1e-12);
}

TEST(RenderKeys, FrameKeyChangesWithPoseFrameAndLook) {
  Scene scene = test::smallBridge(320, 180, 1.0);
  RenderAssets assets;
  assets.shaders["layer.frag"] = "void main() {}";
  std::string look = renderLookKey(scene, assets);
  auto frames = poseSource(scene);
  std::string key = frameKey(look, 3, frames[3]);
  EXPECT_EQ(key, frameKey(look, 3, frames[3]));
  EXPECT_NE(key, frameKey(look, 4, frames[3]));
  EXPECT_NE(key, frameKey(look, 3, frames[4]));
  Scene warmer = scene;
  warmer.lantern.colour.x() = 0.9;
  EXPECT_NE(look, renderLookKey(warmer, assets));
  Scene replanned = scene;
  replanned.planner.iterations += 1;  // planning settings reach frames only through poses
  EXPECT_EQ(look, renderLookKey(replanned, assets));
  assets.shaders["layer.frag"] = "void main() { }";
  EXPECT_NE(look, renderLookKey(scene, assets));
}

}  // namespace
}  // namespace sp
