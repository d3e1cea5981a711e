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
#include "stages/stage_runs.h"

namespace sp {

// Where the render stage takes its poses from.
enum class RenderPoseSource {
  kMotionFile,  // the legs stage's motion.json (the film)
  kKeyFrames,   // the key frames interpolated linearly (previews and renderer tests)
};

// 3: frames deflated by libdeflate (same pixels); 4: puppets facing left; 5: parts and scenery
// given as images (leather grain, cut edges, rivets at the pivots)
inline constexpr const char* kRenderCodeVersion = "render-7";  // 7: frames deflated with igzip at level 1

std::unique_ptr<Stage> makeRenderStage(RenderPoseSource source = RenderPoseSource::kMotionFile,
                                       StageRunsSource runs = linkedStageRuns);

// The stage's run() (render_run.cpp): renders the frames whose key changed, writes frames.json.
Status runRenderStage(RenderPoseSource source, StageContext& ctx);

// Hash of everything but the poses and frame number that changes how frames look.
std::string renderLookKey(const Scene& scene, const RenderAssets& assets);
// Hash of one frame: the look key, its number and its poses.
std::string frameKey(const std::string& lookKey, long index, const FramePoses& poses);

}  // namespace sp
