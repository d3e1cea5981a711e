// FramePool: renders a list of frames on worker threads — one GL context per render thread,
// one render thread per four jobs — and hands each finished frame to one of `jobs` writer
// threads that PNG-encode and write it, so encoding and writing overlap with rendering. A frame's bytes depend only on the frame, never on the threads.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "pipeline/progress.h"
#include "pipeline/scene_model.h"
#include "stages/render/pose_source.h"
#include "stages/render/render_assets.h"

namespace sp {

struct FramePoolOptions {
  int jobs = 1;                   // writer threads; render threads = max(1, jobs / 4)
  std::string backend = "osmesa"; // osmesa | egl
  int pngCompression = 1;         // 0..9
};

// Seconds spent, summed over threads, and how many frames went through.
struct FramePoolTimings {
  double gl = 0;      // drawing, up to glFinish
  double readBack = 0;
  double encode = 0;  // PNG
  double write = 0;   // the deliver callback (file write, cache record)
  long frames = 0;
};

// Receives one finished frame: its index in `frames` and the PNG bytes. Called from writer
// threads, several at once; must be thread-safe.
using FrameSink = std::function<Status(long index, const std::string& png)>;

// Renders frames[i] for every i in `todo`. Stops at the first error (or an interrupt).
Status renderFramePool(const Scene& scene, const RenderAssets& assets, const std::vector<FramePoses>& frames,
                       const std::vector<long>& todo, const FramePoolOptions& options, const FrameSink& sink,
                       Progress* progress, FramePoolTimings* timings);

// PNG bytes of an 8-bit BGR image at a zlib level 0..9 (1-3 Huffman-only, measured fastest).
StatusOr<std::string> encodeFramePng(const cv::Mat& bgr, int level);

}  // namespace sp
