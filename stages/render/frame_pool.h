// FramePool: renders a list of frames on worker threads — one GL context per render thread,
// one render thread per four jobs — and hands each finished frame to one of `jobs` writer
// threads that PNG-encode and write it, so encoding and writing overlap with rendering. A frame's bytes depend only on the frame, never on the threads.
// A frame goes from GL to the file with one copy (the read-back) and one filtering pass: the
// writer reads GL's bottom-up RGB rows as they are.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "formats/frame_png.h"
#include "pipeline/progress.h"
#include "pipeline/scene_model.h"
#include "stages/render/pose_source.h"
#include "stages/render/render_assets.h"

namespace sp {

// Turns a read-back frame (8-bit RGB, row 0 at the bottom) into the bytes of its file.
using FrameEncoder = std::function<StatusOr<std::string>(const cv::Mat& bottomUpRgb)>;

// PNG through FramePngWriter (formats/frame_png.h) at a deflate level 0..9; one per thread.
// `levelOne`: which library deflates level 1 (render_bench times both).
FrameEncoder pngFrameEncoder(int level, LevelOneDeflater levelOne = LevelOneDeflater::kIgzip);

struct FramePoolOptions {
  int jobs = 1;                   // writer threads; render threads = max(1, jobs / 4)
  std::string backend = "osmesa"; // osmesa | egl
  int pngCompression = 1;         // 0..9
  // Makes each writer thread's encoder; unset: pngFrameEncoder(pngCompression). The benchmark
  // sets it to compare encoders.
  std::function<FrameEncoder()> makeEncoder;
};

// Seconds spent, summed over threads, and how many frames went through.
struct FramePoolTimings {
  double gl = 0;      // drawing, up to glFinish
  double readBack = 0;
  double encode = 0;  // PNG
  double write = 0;   // the deliver callback (file write, cache record)
  long frames = 0;
};

// Receives one finished frame: its index in `frames`, the PNG bytes and the pixels they encode
// (8-bit RGB, row 0 at the bottom). Called from writer threads, several at once; must be
// thread-safe.
using FrameSink = std::function<Status(long index, const std::string& png, const cv::Mat& bottomUpRgb)>;

// Renders frames[i] for every i in `todo`. Stops at the first error (or an interrupt).
Status renderFramePool(const Scene& scene, const RenderAssets& assets, const std::vector<FramePoses>& frames,
                       const std::vector<long>& todo, const FramePoolOptions& options, const FrameSink& sink,
                       Progress* progress, FramePoolTimings* timings);

}  // namespace sp
