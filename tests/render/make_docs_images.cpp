// make_docs_images: renders a few frames of each shipped scene for docs/images/ — the whole
// screen at 1280x720 scaled to 640x360, and a 1:1 detail around the puppet. Poses come from
// the scene's built motion (BUILD_OUT/<scene>/motion.json, after `shadowplay build`), or from
// the key frames when there is none.
//
//   make_docs_images OUT_DIR BUILD_OUT scenes/bridge.yaml scenes/boiler.yaml ...
#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "formats/motion_file.h"
#include "pipeline/file_system.h"
#include "pipeline/kinematics.h"
#include "stages/parse/scene_parser.h"
#include "stages/render/gl_context.h"
#include "stages/render/pose_source.h"
#include "stages/render/render_assets.h"
#include "stages/render/shadow_renderer.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: make_docs_images OUT_DIR BUILD_OUT SCENE.yaml...\n");
    return 2;
  }
  std::string outDir = argv[1], buildOut = argv[2];
  sp::RealFileSystem fs;
  auto context = sp::makeGlContext("osmesa");
  if (!context.isOk()) return std::fprintf(stderr, "%s\n", context.status().message().c_str()), 1;
  for (int a = 3; a < argc; ++a) {
    sp::ParseDeps deps;
    auto scene = sp::parseSceneFile(fs, argv[a], deps);
    if (!scene.isOk()) return std::fprintf(stderr, "%s\n", scene.status().message().c_str()), 1;
    auto assets = sp::loadRenderAssets(fs, *scene, sp::shaderDirectory(fs));
    if (!assets.isOk()) return std::fprintf(stderr, "%s\n", assets.status().message().c_str()), 1;
    auto renderer = sp::ShadowRenderer::create((*context)->gl(), *scene, *assets);
    if (!renderer.isOk()) return std::fprintf(stderr, "%s\n", renderer.status().message().c_str()), 1;
    std::string stem = sp::fileStem(argv[a]);
    auto frames = sp::poseSource(*scene);
    auto motionText = fs.readFile(buildOut + "/" + stem + "/" + sp::kMotionJson);
    if (motionText.isOk()) {
      auto motion = sp::motionFileFromJson(*motionText);
      if (!motion.isOk()) return std::fprintf(stderr, "%s\n", motion.status().message().c_str()), 1;
      frames = sp::posesFromMotion(*scene, *motion);
    }
    for (double at : {0.1, 0.5, 0.9}) {
      long index = static_cast<long>(at * (frames.size() - 1));
      cv::Mat image, small;
      const sp::FramePoses& poses = frames[static_cast<size_t>(index)];
      if (!(*renderer)->draw(index, poses.actors, poses.facings, poses.dangling).isOk() ||
          !(*renderer)->readBack(image).isOk())
        return 1;
      cv::resize(image, small, cv::Size(image.cols / 2, image.rows / 2), 0, 0, cv::INTER_AREA);
      char name[256];
      std::snprintf(name, sizeof name, "%s/%s-frame%04ld.png", outDir.c_str(), stem.c_str(), index + 1);
      cv::imwrite(name, small, {cv::IMWRITE_PNG_COMPRESSION, 9});
      std::printf("wrote %s\n", name);
      if (at == 0.5 && !scene->actors.empty()) {  // 1:1 detail around the first actor's pelvis
        const auto& q = frames[index].actors[0];
        double ppm = scene->screen.width / scene->screen.size.x();
        int cx = static_cast<int>(q[0] * ppm), cy = image.rows - static_cast<int>((q[1] + 0.1) * ppm);
        cv::Rect crop(std::clamp(cx - 240, 0, image.cols - 480), std::clamp(cy - 200, 0, image.rows - 400), 480, 400);
        std::snprintf(name, sizeof name, "%s/%s-detail%04ld.png", outDir.c_str(), stem.c_str(), index + 1);
        cv::imwrite(name, image(crop), {cv::IMWRITE_PNG_COMPRESSION, 9});
        std::printf("wrote %s\n", name);
      }
    }
  }
  return 0;
}
