// Helpers for the render tests: small hand-made scenes and one-shot rendering.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "pipeline/scene_model.h"
#include "stages/render/shadow_renderer.h"

namespace sp::test {

// A 2 m x 1 m screen at `width` x `height` px with even light (no weave, vignette, flicker),
// the lantern at (1, 0.5), 1 m behind, `lanternSize` wide, white; one layer "front" at depth 0.
Scene plainScene(int width, int height, double lanternSize);
// An axis-aligned square scenery object on `layer`.
SceneObject squareObject(const std::string& layer, Eigen::Vector2d centre, double side, Eigen::Vector3d colour);
// Renders frame 0 of `scene` (actors at their first pose) with `backend`; empty on failure
// (the reason goes to `error`).
cv::Mat renderFrame(const Scene& scene, const std::string& backend, std::string* error = nullptr, long frame = 0,
                    RenderShortcuts shortcuts = {});
// The bridge scene at a small resolution, its key frames cut to `seconds`.
Scene smallBridge(int width, int height, double seconds);
// Linear light of one 8-bit sRGB channel value.
double linearOf(double srgb8);
// Linear light of a pixel, BGR.
cv::Vec3d linearAt(const cv::Mat& bgr, int x, int y);

}  // namespace sp::test
