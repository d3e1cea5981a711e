#include "tests/render/render_test_support.h"

#include <cmath>

#include "pipeline/file_system.h"
#include "stages/parse/scene_parser.h"
#include "stages/render/gl_context.h"
#include "stages/render/pose_source.h"
#include "stages/render/render_assets.h"
#include "stages/render/shadow_renderer.h"

namespace sp::test {

Scene plainScene(int width, int height, double lanternSize) {
  Scene scene;
  scene.name = "plain";
  scene.file = "plain.yaml";
  scene.screen.size = {2.0, 1.0};
  scene.screen.width = width;
  scene.screen.height = height;
  scene.screen.fps = 25;
  scene.lantern.position = {1.0, 0.5};
  scene.lantern.distance = 1.0;
  scene.lantern.size = lanternSize;
  scene.lantern.colour = {1, 1, 1};
  scene.lantern.flicker = 0;
  scene.layers.push_back({"front", 0.0});
  scene.render.weave = 0;
  scene.render.vignette = 0;
  scene.render.rods = false;
  return scene;
}

SceneObject squareObject(const std::string& layer, Eigen::Vector2d centre, double side, Eigen::Vector3d colour) {
  SceneObject o;
  o.name = "square";
  o.layer = layer;
  double h = side / 2;
  o.outlines.push_back({centre + Eigen::Vector2d(-h, -h), centre + Eigen::Vector2d(h, -h),
                        centre + Eigen::Vector2d(h, h), centre + Eigen::Vector2d(-h, h)});
  o.colour = colour;
  o.opacity = 1;
  return o;
}

cv::Mat renderFrame(const Scene& scene, const std::string& backend, std::string* error, long frame,
                    RenderShortcuts shortcuts) {
  auto fail = [&](const Status& s) {
    if (error) *error = s.message();
    return cv::Mat();
  };
  RealFileSystem fs;
  auto assets = loadRenderAssets(fs, scene, shaderDirectory(fs));
  if (!assets.isOk()) return fail(assets.status());
  auto context = makeGlContext(backend);
  if (!context.isOk()) return fail(context.status());
  auto renderer = ShadowRenderer::create((*context)->gl(), scene, *assets, shortcuts);
  if (!renderer.isOk()) return fail(renderer.status());
  std::vector<Configuration> poses;
  std::vector<int> facings;
  auto frames = poseSource(scene);
  if (!scene.actors.empty()) {
    poses = frames.at(static_cast<size_t>(frame)).actors;
    facings = frames.at(static_cast<size_t>(frame)).facings;
  }
  if (auto s = (*renderer)->draw(frame, poses, facings); !s.isOk()) return fail(s);
  cv::Mat image;
  if (auto s = (*renderer)->readBack(image); !s.isOk()) return fail(s);
  return image;
}

Scene smallBridge(int width, int height, double seconds) {
  RealFileSystem fs;
  ParseDeps deps;
  auto scene = parseSceneFile(fs, std::string(SHADOWPLAY_SOURCE_DIR) + "/scenes/bridge.yaml", deps);
  if (!scene.isOk()) return Scene{};
  scene->screen.width = width;
  scene->screen.height = height;
  for (Actor& actor : scene->actors) actor.keyframes.back().time = seconds;
  return *scene;
}

double linearOf(double c) {
  c /= 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

cv::Vec3d linearAt(const cv::Mat& bgr, int x, int y) {
  cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
  return {linearOf(p[0]), linearOf(p[1]), linearOf(p[2])};
}

}  // namespace sp::test
