#include "stages/render/render_stage.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <opencv2/core.hpp>
#include <nlohmann/json.hpp>

#include "formats/frames_file.h"
#include "formats/motion_file.h"
#include "formats/scene_file.h"
#include "pipeline/hash.h"
#include "pipeline/unit_cache.h"
#include "pipeline/written_hashes.h"
#include "stages/render/frame_pool.h"

namespace sp {

namespace {

// The film's frames: from motion.json, or from the key frames.
StatusOr<std::vector<FramePoses>> framePoses(RenderPoseSource source, StageContext& ctx, const Scene& scene) {
  if (source == RenderPoseSource::kKeyFrames) return poseSource(scene);
  auto text = ctx.fs.readFile(ctx.outPath(kMotionJson));
  if (!text.isOk()) return text.status();
  auto motion = motionFileFromJson(*text);
  if (!motion.isOk()) return motion.status();
  return posesFromMotion(scene, *motion);
}

// Refuses to start when the frames to write would not fit in the free space of the output
// folder: a PNG frame is estimated at half its raw RGB size (the shipped scenes' frames take
// a fifth to a quarter), the full raw size at png_compression 0.
Status checkDiskSpace(StageContext& ctx, const Scene& scene, size_t frameCount) {
  auto free = ctx.fs.freeSpace(ctx.outPath("frames"));
  if (!free.isOk()) return Status::ok();  // nothing to compare with: the writes will say if the disk fills
  double raw = 3.0 * scene.screen.width * scene.screen.height;
  double need = static_cast<double>(frameCount) * (scene.render.pngCompression == 0 ? raw : raw / 2);
  if (need <= static_cast<double>(*free)) return Status::ok();
  return Status::failed(ctx.sceneFile + ": error: the film's " + std::to_string(frameCount) + " frames to render at " +
                        std::to_string(scene.screen.width) + " x " + std::to_string(scene.screen.height) +
                        " need about " + formatBytes(static_cast<std::uint64_t>(need)) + ", but '" + ctx.outDir +
                        "' has " + formatBytes(*free) +
                        " free; free some space, lower screen.resolution or choose another --out");
}

// Keeps a written frame's pixels for the encode stage of this build (WrittenFrames), when
// they fit its budget.
void keepPixels(WrittenFrames& frames, FileSystem& fs, const std::string& path, const cv::Mat& bottomUpRgb) {
  std::optional<FileStat> stat = fs.statFile(path);
  const size_t bytes = bottomUpRgb.total() * bottomUpRgb.elemSize();
  if (!stat || bottomUpRgb.type() != CV_8UC3 || !frames.hasRoomFor(bytes)) return;
  FramePixels pixels;
  pixels.width = bottomUpRgb.cols;
  pixels.height = bottomUpRgb.rows;
  const size_t row = 3 * static_cast<size_t>(pixels.width);
  pixels.rgb.resize(row * static_cast<size_t>(pixels.height));
  for (int y = 0; y < pixels.height; ++y)
    std::memcpy(pixels.rgb.data() + row * static_cast<size_t>(y), bottomUpRgb.ptr(pixels.height - 1 - y), row);
  frames.add(path, *stat, std::move(pixels));
}

// Renders the frames whose key changed, writes frames.json.
Status renderFrames(StageContext& ctx, const Scene& scene, const RenderAssets& assets, const std::string& dir,
                    const std::vector<FramePoses>& frames) {
  std::string look = renderLookKey(scene, assets);

  SP_RETURN_IF_ERROR(ctx.fs.makeDirs(ctx.outPath("frames")));
  UnitCache cache(ctx.fs, ctx.outDir, "render");
  std::vector<long> todo;
  std::vector<std::string> keys(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    long index = static_cast<long>(i);
    keys[i] = frameKey(look, index, frames[i]);
    if (!cache.fresh(framePath(index), keys[i], framePath(index))) todo.push_back(index);
  }
  // Frames past the end of a film that got shorter.
  for (const std::string& name : ctx.fs.listDir(ctx.outPath("frames"))) {
    long number = std::atol(name.c_str());
    if (number > static_cast<long>(frames.size()) || number <= 0)
      SP_RETURN_IF_ERROR(ctx.fs.removeFile(ctx.outPath("frames/" + name)));
  }

  SP_RETURN_IF_ERROR(checkDiskSpace(ctx, scene, todo.size()));

  // Called from several writer threads: each frame has its own file and its own record.
  // Neither waits for the disk. Nothing trusts them unread: a frame is reused only once its
  // bytes hash to its record's (UnitCache::fresh), and the stage is fresh only when its
  // outputs have the hashes its stamp holds, so a frame or record that a power cut lost or
  // cut short is rendered again. Waiting (two fsyncs a frame) made the stage as slow as the
  // disk: the bridge's frames are 234 MB (issue 18).
  FrameSink sink = [&](long index, const std::string& png, const cv::Mat& bottomUpRgb) -> Status {
    std::string path = framePath(index);
    auto hash = writeFileAndRecordHash(ctx.fs, ctx.written, ctx.outPath(path), png, Durability::kUnsynced);
    if (!hash.isOk()) return hash.status();
    if (ctx.frames != nullptr) keepPixels(*ctx.frames, ctx.fs, ctx.outPath(path), bottomUpRgb);
    return cache.recordHash(path, keys[static_cast<size_t>(index)], *hash, Durability::kUnsynced);
  };
  FramePoolOptions options;
  options.jobs = ctx.options.jobs;
  options.backend = ctx.options.gl;
  options.pngCompression = scene.render.pngCompression;
  FramePoolTimings timings;
  ctx.progress.start("render", static_cast<long>(todo.size()));
  Status rendered = renderFramePool(scene, assets, frames, todo, options, sink, &ctx.progress, &timings);
  ctx.progress.finish();
  SP_RETURN_IF_ERROR(rendered);

  FramesIndex index{scene.screen.fps, scene.screen.width, scene.screen.height, {}};
  for (size_t i = 0; i < frames.size(); ++i) index.files.push_back(framePath(static_cast<long>(i)));
  SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kFramesIndexJson), framesIndexJson(index)));

  char note[300];
  double n = std::max<double>(1, static_cast<double>(timings.frames));
  std::snprintf(note, sizeof note,
                "rendered %zu of %zu frames (%zu reused) with %s, -j %d; per frame, thread-summed: GL %.1f ms, "
                "read-back %.1f ms, PNG %.1f ms, write %.1f ms",
                todo.size(), frames.size(), frames.size() - todo.size(), options.backend.c_str(),
                std::max(1, options.jobs), 1e3 * timings.gl / n, 1e3 * timings.readBack / n, 1e3 * timings.encode / n,
                1e3 * timings.write / n);
  ctx.notes.push_back(note);
  for (const std::string& file : shaderFileNames()) ctx.discoveredInputs.push_back(joinPath(dir, file));
  return Status::ok();
}

}  // namespace

Status runRenderStage(RenderPoseSource source, StageContext& ctx) {
  auto scene = loadParsedScene(ctx);
  if (!scene.isOk()) return scene.status();
  std::string dir = shaderDirectory(ctx.fs);
  auto assets = loadRenderAssets(ctx.fs, *scene, dir);
  if (!assets.isOk()) return assets.status();
  auto frames = framePoses(source, ctx, *scene);
  if (!frames.isOk()) return frames.status();
  return renderFrames(ctx, *scene, *assets, dir, *frames);
}

std::string renderLookKey(const Scene& scene, const RenderAssets& assets) {
  nlohmann::json j = sceneJsonValue(scene);
  // Only what changes the picture: key frames enter through each frame's poses, planning
  // settings through the motion; file locations do not matter, their contents' hashes do.
  j.erase("file");
  j.erase("pattern");
  j.erase("timing");
  j.erase("video");
  j.erase("name");
  unsigned long long seed = scene.planner.seed;
  j.erase("planner");
  j["flicker_seed"] = seed;
  if (j.contains("actors"))
    for (auto& actor : j["actors"]) {
      actor.erase("keyframes");
      if (actor.contains("puppet")) actor["puppet"].erase("file");
    }
  KeyHasher h;
  h.add("code", kRenderCodeVersion).add("scene", j.dump());
  for (auto& [file, text] : assets.shaders) h.add(file, text);
  return h.hex();
}

std::string frameKey(const std::string& lookKey, long index, const FramePoses& poses) {
  KeyHasher h;
  h.add("look", lookKey).add("frame", std::to_string(index));
  char value[40];
  for (const Configuration& q : poses.actors)
    for (double v : q) {
      std::snprintf(value, sizeof value, "%.17g", v);
      h.add(value);
    }
  for (size_t a = 0; a < poses.facings.size(); ++a)  // a mirrored puppet is another picture
    if (poses.facings[a] < 0) h.add("facing-left " + std::to_string(a));
  for (size_t a = 0; a < poses.dangling.size(); ++a)  // where the tassels swing
    for (double v : poses.dangling[a]) {
      std::snprintf(value, sizeof value, "%.17g", v);
      h.add("dangling " + std::to_string(a) + " " + value);
    }
  return h.hex();
}

}  // namespace sp
