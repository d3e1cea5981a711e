// Props and dangling parts in the picture (issue 14): the general's sword and helmet tassel are
// drawn where their outlines lie, and a dangling part's angle turns it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pipeline/file_system.h"
#include "pipeline/kinematics.h"
#include "stages/parse/puppet_parser.h"
#include "stages/render/pose_source.h"
#include "tests/render/render_test_support.h"

namespace sp {
namespace {

// The small bridge with the general in the scholar's place, rods off.
Scene bridgeWithGeneral() {
  Scene scene = test::smallBridge(640, 360, 2.0);
  scene.render.rods = false;
  RealFileSystem fs;
  ParseDeps deps;
  auto general = parsePuppetFile(fs, std::string(SHADOWPLAY_SOURCE_DIR) + "/puppets/general/puppet.yaml", deps);
  EXPECT_TRUE(general.isOk()) << general.status().message();
  if (general.isOk()) scene.actors[0].puppet = *general;
  return scene;
}

// The pixel box (x0, y0, x1, y1) of world outlines on the 640 x 360 frame, grown by `pad` px.
cv::Rect pixelBox(const Scene& scene, const std::vector<Polygon>& outlines, int pad) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const Polygon& outline : outlines)
    for (const Eigen::Vector2d& p : outline) {
      const double px = p.x() / scene.screen.size.x() * 640, py = (scene.screen.size.y() - p.y()) / scene.screen.size.y() * 360;
      x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
    }
  return cv::Rect(cv::Point(static_cast<int>(x0) - pad, static_cast<int>(y0) - pad),
                  cv::Point(static_cast<int>(x1) + pad + 1, static_cast<int>(y1) + pad + 1));
}

TEST(ExtraPartsRender, PropAndDanglingPartAreDrawnWhereTheyLie) {
  Scene scene = bridgeWithGeneral();
  ASSERT_EQ(scene.actors[0].puppet.props.size(), 1u);
  Scene bare = scene;
  bare.actors[0].puppet.props.clear();
  bare.actors[0].puppet.dangling.clear();
  std::string error;
  const cv::Mat with = test::renderFrame(scene, "osmesa", &error), without = test::renderFrame(bare, "osmesa", &error);
  ASSERT_FALSE(with.empty() || without.empty()) << error;
  const Puppet& puppet = scene.actors[0].puppet;
  const Configuration q = poseSource(scene)[0].actors[0];
  const auto frames = Kinematics(puppet).jointFrames(q);
  const Polygon sword = extraPartOutline(puppet.props[0], extraPartFrame(frames, puppet.props[0], puppet.props[0].angle));
  const Polygon tassel =
      extraPartOutline(puppet.dangling[0], extraPartFrame(frames, puppet.dangling[0], puppet.dangling[0].angle));
  const cv::Rect swordBox = pixelBox(scene, {sword}, 3), tasselBox = pixelBox(scene, {tassel}, 3);
  long inSword = 0, inTassel = 0, elsewhere = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 640; ++x) {
      const double a = test::linearAt(with, x, y)[1], b = test::linearAt(without, x, y)[1];
      if (std::abs(a - b) < 0.02) continue;
      const cv::Point p(x, y);
      if (swordBox.contains(p)) ++inSword;
      else if (tasselBox.contains(p)) ++inTassel;
      else ++elsewhere;
    }
  // Both cast their shadow (a sword 0.4 m long is ~80 px, a 13 cm tassel ~25 px long), and
  // nothing else changes.
  EXPECT_GT(inSword, 150);
  EXPECT_GT(inTassel, 40);
  EXPECT_EQ(elsewhere, 0);
}

TEST(ExtraPartsRender, ADanglingPartTurnsByItsAngle) {
  Scene scene = bridgeWithGeneral();
  ASSERT_EQ(scene.actors[0].puppet.dangling.size(), 1u);
  std::string error;
  const cv::Mat hanging = test::renderFrame(scene, "osmesa", &error);
  scene.actors[0].puppet.dangling[0].angle = 0.8;  // its rest angle: what a key-frame preview shows
  const cv::Mat swung = test::renderFrame(scene, "osmesa", &error);
  ASSERT_FALSE(hanging.empty() || swung.empty()) << error;
  EXPECT_GT(cv::norm(hanging, swung, cv::NORM_L1), 1000.0);
}

}  // namespace
}  // namespace sp
