// The look, measured on small hand-made scenes: sharpness and dye on the screen, magnification
// and penumbra behind it, light through carved holes, determinism, and both GL backends.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>

#include "stages/render/frame_pool.h"
#include "stages/render/pose_source.h"
#include "stages/render/render_assets.h"
#include "stages/render/shadow_optics.h"
#include "pipeline/file_system.h"
#include "tests/render/render_test_support.h"

namespace sp {
namespace {

using test::linearAt;

// Where a falling edge of a row profile crosses fractions of the way from its light level to
// its dark level, in px (sub-pixel, by linear interpolation).
struct EdgeCrossings {
  double at10 = 0, at50 = 0, at90 = 0;
};

// Scans row y from x0 towards x1 (light outside, dark inside) in channel c (linear light).
EdgeCrossings fallingEdge(const cv::Mat& image, int y, int x0, int x1, int c, double light, double dark) {
  EdgeCrossings e;
  int step = x1 > x0 ? 1 : -1;
  auto level = [&](int x) { return (light - linearAt(image, x, y)[c]) / (light - dark); };
  auto cross = [&](double f) {
    for (int x = x0; x != x1; x += step) {
      double a = level(x), b = level(x + step);
      if (a < f && b >= f) return x + step * (f - a) / (b - a) + 0.5;  // pixel centres at +0.5
    }
    return -1.0;
  };
  e.at10 = cross(0.1);
  e.at50 = cross(0.5);
  e.at90 = cross(0.9);
  return e;
}

TEST(ShadowRender, PartOnTheScreenIsSharpAndShowsItsDye) {
  Scene scene = test::plainScene(400, 200, 0.1);
  Eigen::Vector3d dye(0.7, 0.25, 0.1);
  scene.objects.push_back(test::squareObject("front", {0.6, 0.5}, 0.4, dye));
  std::string error;
  cv::Mat image = test::renderFrame(scene, "osmesa", &error);
  ASSERT_FALSE(image.empty()) << error;

  cv::Vec3d background = linearAt(image, 300, 100), inside = linearAt(image, 120, 100);
  for (int c = 0; c < 3; ++c) {  // BGR against the dye's RGB
    double expected = dye[2 - c];
    EXPECT_NEAR(inside[c] / background[c], expected, 0.02 + 0.04 * expected) << "channel " << c;
  }
  // The square spans x 0.4..0.8 m = 80..160 px; its right edge rises within about a pixel.
  EdgeCrossings e = fallingEdge(image, 100, 190, 120, 1, background[1], inside[1]);
  EXPECT_NEAR(e.at50, 160.0, 1.0);
  EXPECT_LT(std::abs(e.at90 - e.at10), 1.5) << "10-90 % rise at depth 0 should be sharp";
}

TEST(ShadowRender, DeeperPartIsMagnifiedAndBlurredByItsPenumbra) {
  const double depth = 0.3, lanternSize = 0.2333;  // penumbra 0.1 m = 20 px at 200 px/m
  Scene scene = test::plainScene(400, 200, lanternSize);
  scene.layers.push_back({"deep", depth});
  Eigen::Vector2d centre(0.8, 0.5);
  const double side = 0.3;
  scene.objects.push_back(test::squareObject("deep", centre, side, {0.1, 0.1, 0.1}));
  std::string error;
  cv::Mat image = test::renderFrame(scene, "osmesa", &error);
  ASSERT_FALSE(image.empty()) << error;

  const double ppm = 200, m = shadowMagnification(scene.lantern, depth);
  ASSERT_NEAR(m, 1 / 0.7, 1e-9);
  Eigen::Vector2d shadowCentre = screenFromLayer(scene.lantern, depth, centre);
  double left = (shadowCentre.x() - side * m / 2) * ppm, right = (shadowCentre.x() + side * m / 2) * ppm;
  int inner = static_cast<int>(shadowCentre.x() * ppm), y = 100;
  double light = linearAt(image, 5, y)[1], dark = linearAt(image, inner, y)[1];
  EdgeCrossings l = fallingEdge(image, y, 2, inner, 1, light, dark);
  EdgeCrossings r = fallingEdge(image, y, 395, inner, 1, light, dark);
  EXPECT_NEAR(l.at50, left, 1.5) << "left edge of the magnified shadow";
  EXPECT_NEAR(r.at50, right, 1.5) << "right edge of the magnified shadow";
  EXPECT_NEAR(r.at50 - l.at50, side * m * ppm, 1.5) << "width = side * D / (D - d)";

  // The penumbra: width w = size * d / (D - d); modelled as a Gaussian of sigma w / 4, whose
  // 10-90 % rise is 2.563 sigma and whose 2-98 % rise is about w.
  double widthPx = penumbraWidth(scene.lantern, depth) * ppm;
  ASSERT_NEAR(widthPx, 20.0, 0.1);
  double expectedRise = 2.563 * widthPx / 4;
  EXPECT_NEAR(l.at90 - l.at10, expectedRise, 1.5);
  EXPECT_NEAR(r.at10 - r.at90, expectedRise, 1.5);
  std::printf("penumbra %.1f px: measured 10-90 %% rise %.2f / %.2f px, expected %.2f px\n", widthPx,
              l.at90 - l.at10, r.at10 - r.at90, expectedRise);
}

TEST(ShadowRender, DeeperLayersAreDimmerAndLessSaturated) {
  Scene scene = test::plainScene(400, 200, 0.05);
  scene.layers.push_back({"deep", 0.4});
  Eigen::Vector3d dye(0.8, 0.2, 0.1);
  scene.objects.push_back(test::squareObject("front", {0.4, 0.5}, 0.3, dye));
  scene.objects.push_back(test::squareObject("deep", {1.45, 0.5}, 0.2, dye));
  cv::Mat image = test::renderFrame(scene, "osmesa");
  ASSERT_FALSE(image.empty());
  cv::Vec3d front = linearAt(image, 80, 100);
  Eigen::Vector2d deepCentre = screenFromLayer(scene.lantern, 0.4, {1.45, 0.5});
  cv::Vec3d deep = linearAt(image, static_cast<int>(deepCentre.x() * 200), 100);
  auto saturation = [](cv::Vec3d c) { return (c[2] - c[0]) / (c[2] + 1e-9); };  // red vs blue
  EXPECT_LT(saturation(deep), saturation(front) - 0.1);
  EXPECT_LT(deep[2], front[2]) << "the red light through the deep piece is dimmer";
}

TEST(ShadowRender, LightPassesThroughACarvedHole) {
  // A hide texture (dyed, alpha 0.8) with a square carved hole in the middle.
  std::string dir = (std::filesystem::temp_directory_path() / ("render_hole_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  cv::Mat hide(64, 64, CV_8UC4, cv::Scalar(60, 40, 170, 205));
  hide(cv::Rect(20, 20, 24, 24)).setTo(cv::Scalar(0, 0, 0, 0));
  std::string path = dir + "/hide.png";
  ASSERT_TRUE(cv::imwrite(path, hide));

  Scene scene = test::plainScene(400, 200, 0.1);
  SceneObject piece = test::squareObject("front", {0.625, 0.625}, 0.25, {1, 1, 1});  // one texture tile
  piece.texture = path;
  scene.objects.push_back(piece);
  cv::Mat image = test::renderFrame(scene, "osmesa");
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(image.empty());

  cv::Vec3d background = linearAt(image, 300, 40);
  cv::Vec3d hole = linearAt(image, 125, 200 - 125);   // world (0.625, 0.625)
  cv::Vec3d leather = linearAt(image, 105, 200 - 105);  // world (0.525, 0.525): dyed hide
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(hole[c] / background[c], 1.0, 0.03) << "channel " << c;
  EXPECT_LT(leather[0] / background[0], 0.2) << "blue is held back by the red dye";
  EXPECT_GT(leather[2], 3 * leather[0]) << "the hide glows red";
}

TEST(ShadowRender, APuppetFacingLeftIsItsMirrorImageAboutThePelvis) {
  // The bridge's scholar on the screen plane (sharp, unmagnified), rods off: the pixels his
  // shadow darkens, facing left, are those facing right mirrored about the pelvis's column.
  Scene scene = test::smallBridge(640, 360, 10.0);
  scene.render.rods = false;
  Scene empty = scene;
  empty.actors.clear();
  const cv::Mat background = test::renderFrame(empty, "osmesa");
  const cv::Mat right = test::renderFrame(scene, "osmesa");
  scene.actors[0].facing = "left";
  const cv::Mat left = test::renderFrame(scene, "osmesa");
  ASSERT_FALSE(background.empty() || right.empty() || left.empty());
  auto dark = [&](const cv::Mat& image, int x, int y) {
    return linearAt(image, x, y)[1] < 0.7 * linearAt(background, x, y)[1];
  };
  const double pelvis = scene.actors[0].keyframes[0].q[0].value() / scene.screen.size.x() * 640;
  long both = 0, either = 0, shadow = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 640; ++x) {
      const int mx = static_cast<int>(std::lround(2 * pelvis - x - 1));
      const bool l = dark(left, x, y), r = mx >= 0 && mx < 640 && dark(right, mx, y);
      both += l && r;
      either += l || r;
      shadow += dark(right, x, y);
    }
  EXPECT_GT(shadow, 500);  // the puppet is there
  EXPECT_GT(static_cast<double>(both) / static_cast<double>(either), 0.9);
  EXPECT_NE(cv::norm(left, right, cv::NORM_L1), 0.0);  // and the picture did change
}

// A scene whose one actor shows only its pelvis part: a 0.4 m square of dyed hide given as an
// image (the leather model: grain, cut edges) with a 0.15 m square carved through its middle.
Scene carvedPartScene(const std::string& imagePath, double depth) {
  Scene scene = test::plainScene(400, 200, 0.1);
  scene.layers.push_back({"deep", depth});
  Actor actor;
  actor.name = "cut_out";
  actor.layer = depth > 0 ? "deep" : "front";
  actor.puppet.name = "square";
  for (int id = 1; id <= kJointCount; ++id) {
    Joint joint;
    joint.id = id;
    joint.parent = id == 1 ? 0 : 1;
    joint.minAngle = -1, joint.maxAngle = 1;
    actor.puppet.joints.push_back(joint);
  }
  Part& part = actor.puppet.joints[0].part;
  part.texture = imagePath;
  part.fromImage = true;
  part.imageMin = {-0.2, -0.2};
  part.imageMax = {0.2, 0.2};
  for (double t : {0.0, 1.0}) {
    KeyFrame k;
    k.time = t;
    k.q.fill(0.0);
    k.q[0] = 1.0, k.q[1] = 0.5;
    actor.keyframes.push_back(k);
  }
  scene.actors.push_back(actor);
  return scene;
}

TEST(ShadowRender, CarvedHoleInAPartShowsTheLitScreen) {
  std::string dir = (std::filesystem::temp_directory_path() / ("render_part_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  cv::Mat hide(160, 160, CV_8UC4, cv::Scalar(60, 40, 170, 205));
  hide(cv::Rect(50, 50, 60, 60)).setTo(cv::Scalar(0, 0, 0, 0));
  std::string path = dir + "/hide.png";
  ASSERT_TRUE(cv::imwrite(path, hide));
  cv::Mat sharp = test::renderFrame(carvedPartScene(path, 0.0), "osmesa");
  cv::Mat deep = test::renderFrame(carvedPartScene(path, 0.3), "osmesa");
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(sharp.empty());
  ASSERT_FALSE(deep.empty());

  // At depth 0 the part spans x 160..240 px, y 60..140 px (rows from the top); the hole 185..215.
  auto grey = [](cv::Vec3d c) { return 0.0722 * c[0] + 0.7152 * c[1] + 0.2126 * c[2]; };
  double open = grey(linearAt(sharp, 300, 100)), hole = grey(linearAt(sharp, 200, 100));
  double leather = 0, edge = 0;  // a column of hide inside the part, and the column beside the hole
  for (int y = 86; y <= 114; ++y) {
    leather += grey(linearAt(sharp, 172, y)) / 29;
    edge += grey(linearAt(sharp, 184, y)) / 29;
  }
  EXPECT_NEAR(hole / open, 1.0, 0.10) << "a carved hole at depth 0 passes the lantern's light";
  EXPECT_LT(leather / open, 0.6) << "the dyed hide holds light back";
  EXPECT_LT(edge, leather) << "the cut edge beside the hole is darker than the hide";
  // Behind the screen the same hole is softened: its middle still lit, its border blurred by
  // the penumbra (sigma about 2 px here): the step across it, one pixel either side, over the
  // whole step from the hole's middle to the hide beyond.
  const double m = shadowMagnification(carvedPartScene(path, 0.3).lantern, 0.3);
  int holeEdge = static_cast<int>(std::lround(200 + 15 * m));  // px: the hole's right edge, magnified
  auto steepness = [&](const cv::Mat& image, int edge, int hideX) {
    double full = grey(linearAt(image, 200, 100)) - grey(linearAt(image, hideX, 100));
    return (grey(linearAt(image, edge - 1, 100)) - grey(linearAt(image, edge + 1, 100))) / full;
  };
  EXPECT_GT(grey(linearAt(deep, 200, 100)) / grey(linearAt(deep, 380, 100)), 0.6);
  EXPECT_GT(steepness(sharp, 215, 228), 0.8) << "sharp on the screen";
  EXPECT_LT(steepness(deep, holeEdge, 240), 0.6) << "the penumbra softens the hole's edge as it does the outline";
}

TEST(ShadowRender, SameFrameTwiceGivesTheSameBytes) {
  Scene scene = test::smallBridge(320, 180, 1.0);
  ASSERT_FALSE(scene.actors.empty());
  cv::Mat a = test::renderFrame(scene, "osmesa", nullptr, 12), b = test::renderFrame(scene, "osmesa", nullptr, 12);
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

// A still group is blurred only near its scenery; the picture must be the one the blur of the
// whole buffer gives, penumbra included, also for scenery cut by the buffer's edge.
TEST(ShadowRender, BlurringOnlyNearStillSceneryGivesTheSameBytes) {
  RenderShortcuts everywhere;
  everywhere.blurNearSceneryOnly = false;
  Scene bridge = test::smallBridge(320, 180, 1.0);  // image scenery in two still groups
  cv::Mat near = test::renderFrame(bridge, "osmesa", nullptr, 12), all = test::renderFrame(bridge, "osmesa", nullptr, 12, everywhere);
  ASSERT_FALSE(near.empty());
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(cv::norm(near, all, cv::NORM_INF), 0.0);

  Scene scene = test::plainScene(320, 160, 0.2);
  scene.layers.push_back({"deep", 0.3});  // sigma ~3.4 px at 160 px/m
  scene.objects.push_back(test::squareObject("deep", {0.6, 0.5}, 0.2, {0.2, 0.2, 0.2}));
  scene.objects.push_back(test::squareObject("deep", {1.95, 0.02}, 0.2, {0.3, 0.5, 0.2}));  // off the corner
  cv::Mat a = test::renderFrame(scene, "osmesa"), b = test::renderFrame(scene, "osmesa", nullptr, 0, everywhere);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  // The first square's shadow spans x 0.286..0.571 m (magnified 1/0.7 about the lantern at
  // x 1 m), px 45.7..91.4; its penumbra still darkens a pixel 4 px outside, none 35 px away.
  const int y = 80;
  EXPECT_LT(linearAt(a, 41, y)[1], 0.97 * linearAt(a, 10, y)[1]);
  EXPECT_EQ(linearAt(a, 10, y), linearAt(a, 5, y));
}

TEST(ShadowRender, PoolGivesTheSameBytesWithOneOrEightJobs) {
  Scene scene = test::smallBridge(320, 180, 0.5);
  RealFileSystem fs;
  auto assets = loadRenderAssets(fs, scene, shaderDirectory(fs));
  ASSERT_TRUE(assets.isOk()) << assets.status().message();
  auto frames = poseSource(scene);
  std::vector<long> todo;
  for (size_t i = 0; i < frames.size(); ++i) todo.push_back(static_cast<long>(i));
  auto run = [&](int jobs) {
    std::map<long, std::string> out;
    std::mutex mutex;
    FramePoolOptions options;
    options.jobs = jobs;
    FrameSink sink = [&](long index, const std::string& png, const cv::Mat&) {
      std::lock_guard<std::mutex> lock(mutex);
      out[index] = png;
      return Status::ok();
    };
    Status s = renderFramePool(scene, *assets, frames, todo, options, sink, nullptr, nullptr);
    EXPECT_TRUE(s.isOk()) << s.message();
    return out;
  };
  auto one = run(1), eight = run(8);  // 8 jobs: two GL contexts, eight writers
  ASSERT_EQ(one.size(), frames.size());
  EXPECT_EQ(one, eight);
}

TEST(ShadowRender, PoolFramesDecodeToTheRenderedPixels) {
  // The pool hands GL's bottom-up RGB rows straight to the PNG writer; a PNG decoder must see
  // the picture readBack gives, row 0 at the top, in BGR.
  Scene scene = test::smallBridge(320, 180, 1.0);
  RealFileSystem fs;
  auto assets = loadRenderAssets(fs, scene, shaderDirectory(fs));
  ASSERT_TRUE(assets.isOk()) << assets.status().message();
  auto frames = poseSource(scene);
  ASSERT_GT(frames.size(), 12u);
  std::map<long, std::string> out;
  std::mutex mutex;
  FramePoolOptions options;
  FrameSink sink = [&](long index, const std::string& png, const cv::Mat&) {
    std::lock_guard<std::mutex> lock(mutex);
    out[index] = png;
    return Status::ok();
  };
  for (int level : {0, 1, 9}) {
    options.pngCompression = level;
    ASSERT_TRUE(renderFramePool(scene, *assets, frames, {12}, options, sink, nullptr, nullptr).isOk());
    cv::Mat decoded = cv::imdecode(std::vector<uchar>(out[12].begin(), out[12].end()), cv::IMREAD_UNCHANGED);
    cv::Mat rendered = test::renderFrame(scene, "osmesa", nullptr, 12);
    ASSERT_EQ(decoded.type(), CV_8UC3) << "level " << level;
    ASSERT_EQ(decoded.size(), rendered.size());
    EXPECT_EQ(cv::norm(decoded, rendered, cv::NORM_INF), 0.0) << "level " << level;
  }
}

TEST(ShadowRender, OsMesaAndEglAgree) {
  Scene scene = test::smallBridge(320, 180, 1.0);
  std::string error;
  cv::Mat viaEgl = test::renderFrame(scene, "egl", &error, 10);
  if (viaEgl.empty()) GTEST_SKIP() << "EGL cannot start here: " << error;
  cv::Mat viaOsMesa = test::renderFrame(scene, "osmesa", &error, 10);
  ASSERT_FALSE(viaOsMesa.empty()) << error;
  cv::Mat diff;
  cv::absdiff(viaEgl, viaOsMesa, diff);
  double worst = cv::norm(diff, cv::NORM_INF), mean = cv::mean(diff)[0];
  std::printf("osmesa vs egl: largest difference %.0f, mean %.4f (8-bit levels)\n", worst, mean);
  EXPECT_LE(worst, 2.0);
  EXPECT_LE(mean, 0.1);
}

}  // namespace
}  // namespace sp
