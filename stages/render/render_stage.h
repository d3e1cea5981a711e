// The render stage: every frame of the film as a PNG (frames/00001.png ...), cached one by one.
// A frame re-renders only when its own key changes: its poses, the frame number (flicker),
// the lantern, screen, layers, scenery, puppet meshes and textures, render settings, shaders.
#pragma once

#include <memory>
#include <string>

#include "pipeline/scene_model.h"
#include "pipeline/stage.h"
#include "stages/render/pose_source.h"
#include "stages/render/render_assets.h"

namespace sp {

// Where the render stage takes its poses from.
enum class RenderPoseSource {
  kMotionFile,  // the legs stage's motion.json (the film)
  kKeyFrames,   // the key frames interpolated linearly (previews and renderer tests)
};

std::unique_ptr<Stage> makeRenderStage(RenderPoseSource source = RenderPoseSource::kMotionFile);

// Hash of everything but the poses and frame number that changes how frames look.
std::string renderLookKey(const Scene& scene, const RenderAssets& assets);
// Hash of one frame: the look key, its number and its poses.
std::string frameKey(const std::string& lookKey, long index, const FramePoses& poses);

}  // namespace sp
