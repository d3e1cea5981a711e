// render_bench: frames per second of the render stage on the bridge scene at 1280x720 and
// 1920x1080, with the breakdown (GL drawing, read-back, PNG encoding, writing) and the floor
// (clear + read-back + PNG + write only), the frame writer (libdeflate, formats/frame_png.h)
// side by side with the libpng-through-OpenCV writing it replaced. Prints figures; asserts nothing.
//
// Also: the once-per-render-thread setup (context, uploads, the baked background), GL's CPU per
// frame (llvmpipe's threads included), and each whole-stage run's CPU per frame with that setup
// taken out (the steady state a longer film tends to).
//
//   render_bench [--frames N] [--backend osmesa|egl] [--scene scenes/bridge.yaml] [--stage-only]
//   --stage-only: GL and the whole stage at -j 2 with the frame writer in use (for perf record)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <sys/resource.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/file_system.h"
#include "stages/parse/scene_parser.h"
#include "stages/render/frame_pool.h"
#include "stages/render/gl_context.h"
#include "stages/render/pose_source.h"
#include "stages/render/render_assets.h"
#include "stages/render/shadow_renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds this process has used, all threads (llvmpipe's rasterisers included).
double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

int fail(const sp::Status& s) {
  std::fprintf(stderr, "render_bench: %s\n", s.message().c_str());
  return 1;
}

// Frames spread evenly over the film, so the puppet crosses the whole screen.
std::vector<long> spreadFrames(size_t total, int count) {
  std::vector<long> picks;
  for (int i = 0; i < count; ++i) picks.push_back(static_cast<long>((total - 1) * i / std::max(1, count - 1)));
  return picks;
}

// The frame writing before libdeflate: flip to top-down BGR, then libpng through OpenCV at the
// level, Huffman-only at 1-3 (what frame_pool did until issue 18).
sp::StatusOr<std::string> libpngEncode(const cv::Mat& bottomUpRgb, int level) {
  cv::Mat topDown, bgr;
  cv::flip(bottomUpRgb, topDown, 0);
  cv::cvtColor(topDown, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> bytes;
  std::vector<int> params{cv::IMWRITE_PNG_COMPRESSION, level, cv::IMWRITE_PNG_STRATEGY,
                          level >= 1 && level <= 3 ? cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY
                                                   : cv::IMWRITE_PNG_STRATEGY_DEFAULT};
  if (!cv::imencode(".png", bgr, bytes, params)) return sp::Status::failed("libpng encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

int main(int argc, char** argv) {
  int frameCount = 60;
  std::string backend = "osmesa", sceneFile = "scenes/bridge.yaml";
  bool stageOnly = false;  // --stage-only: only the whole stage at -j 2 (for perf record)
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--stage-only")) stageOnly = true;
    else if (i + 1 >= argc) break;
    else if (!std::strcmp(argv[i], "--frames")) frameCount = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--backend")) backend = argv[++i];
    else if (!std::strcmp(argv[i], "--scene")) sceneFile = argv[++i];
  }
  sp::RealFileSystem fs;
  sp::ParseDeps deps;
  auto parsed = sp::parseSceneFile(fs, sceneFile, deps);
  if (!parsed.isOk()) return fail(parsed.status());
  std::string tempDir = (std::filesystem::temp_directory_path() / ("render_bench_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(tempDir);

  auto loadAverage = [] {
    std::string text = "?";
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
      char buffer[64] = {0};
      if (std::fgets(buffer, sizeof buffer, f)) text = std::string(buffer, strcspn(buffer, "\n"));
      std::fclose(f);
    }
    return text;
  };
  std::printf("render_bench: %s, %d frames per figure (whole stage: %d), backend %s, %u cores, load average %s\n",
              sceneFile.c_str(), frameCount, 3 * frameCount, backend.c_str(), std::thread::hardware_concurrency(),
              loadAverage().c_str());
  const int sizes[][2] = {{1280, 720}, {1920, 1080}};
  for (auto& size : sizes) {
    sp::Scene scene = *parsed;
    scene.screen.width = size[0];
    scene.screen.height = size[1];
    auto assets = sp::loadRenderAssets(fs, scene, sp::shaderDirectory(fs));
    if (!assets.isOk()) return fail(assets.status());
    std::vector<sp::FramePoses> frames = sp::poseSource(scene);
    std::vector<long> picks = spreadFrames(frames.size(), frameCount);

    double gl = 0, read = 0, floorSeconds = 0, glCpu = 0;
    std::map<int, double> encodeSeconds;
    std::map<int, size_t> encodeBytes;
    double libpngSeconds = 0;
    size_t libpngBytes = 0;
    double libdeflateOneSeconds = 0;
    size_t libdeflateOneBytes = 0;
    std::string description;
    cv::Mat lastImage;
    double setupSeconds = 0, setupCpu = 0;
    {
      auto setup0 = Clock::now();
      double setupCpu0 = cpuSeconds();
      auto context = sp::makeGlContext(backend);
      if (!context.isOk()) return fail(context.status());
      description = (*context)->describe();
      auto renderer = sp::ShadowRenderer::create((*context)->gl(), scene, *assets);
      if (!renderer.isOk()) return fail(renderer.status());
      setupSeconds = since(setup0);
      setupCpu = cpuSeconds() - setupCpu0;
      cv::Mat image;
      for (int w = 0; w < 3; ++w) {  // warm-up: shader compilation, first allocations
        if (auto s = (*renderer)->draw(picks[0], frames[static_cast<size_t>(picks[0])].actors); !s.isOk()) return fail(s);
        if (auto s = (*renderer)->readBackBottomUpRgb(image); !s.isOk()) return fail(s);
      }
      std::vector<cv::Mat> samples;
      for (long f : picks) {
        double cpu0 = cpuSeconds();
        auto t0 = Clock::now();
        if (auto s = (*renderer)->draw(f, frames[static_cast<size_t>(f)].actors); !s.isOk()) return fail(s);
        auto t1 = Clock::now();
        if (auto s = (*renderer)->readBackBottomUpRgb(image); !s.isOk()) return fail(s);
        gl += std::chrono::duration<double>(t1 - t0).count();
        read += since(t1);
        glCpu += cpuSeconds() - cpu0;
        if (samples.size() < 8) samples.push_back(image.clone());
      }
      // Each writer side by side on the same frames: libpng at level 1 as before, libdeflate at 0-9.
      for (int level : {1}) {
        if (stageOnly) break;
        auto t0 = Clock::now();
        for (const cv::Mat& m : samples) {
          auto png = libpngEncode(m, level);
          if (!png.isOk()) return fail(png.status());
          libpngBytes += png->size();
        }
        libpngSeconds = since(t0) / samples.size();
        libpngBytes /= samples.size();
      }
      for (int level : {0, 1, 3, 6, 9}) {
        if (stageOnly) break;
        sp::FrameEncoder encode = sp::pngFrameEncoder(level);
        auto t0 = Clock::now();
        for (const cv::Mat& m : samples) {
          auto png = encode(m);
          if (!png.isOk()) return fail(png.status());
          encodeBytes[level] += png->size();
        }
        encodeSeconds[level] = since(t0) / samples.size();
        encodeBytes[level] /= samples.size();
      }
      if (!stageOnly) {  // level 1 as it was before igzip, beside igzip's
        sp::FrameEncoder encode = sp::pngFrameEncoder(1, sp::LevelOneDeflater::kLibdeflate);
        auto t0 = Clock::now();
        for (const cv::Mat& m : samples) {
          auto png = encode(m);
          if (!png.isOk()) return fail(png.status());
          libdeflateOneBytes += png->size();
        }
        libdeflateOneSeconds = since(t0) / samples.size();
        libdeflateOneBytes /= samples.size();
      }
      lastImage = samples.back();
      // The floor: clear, read back, encode at the scene's level, write.
      sp::FrameEncoder encode = sp::pngFrameEncoder(scene.render.pngCompression);
      auto t0 = Clock::now();
      for (size_t i = 0; i < picks.size() && !stageOnly; ++i) {
        if (auto s = (*renderer)->drawNothing(); !s.isOk()) return fail(s);
        if (auto s = (*renderer)->readBackBottomUpRgb(image); !s.isOk()) return fail(s);
        auto png = encode(image);
        if (!png.isOk()) return fail(png.status());
        if (auto s = fs.writeFileAtomic(tempDir + "/floor.png", *png); !s.isOk()) return fail(s);
      }
      floorSeconds = since(t0) / picks.size();
    }
    double n = static_cast<double>(picks.size());
    std::printf("\n%dx%d  (%s)\n", size[0], size[1], description.c_str());
    std::printf("  context + renderer setup (once per render thread) %.0f ms, CPU %.0f ms\n", 1e3 * setupSeconds,
                1e3 * setupCpu);
    std::printf("  GL draw (all layers, blur, composite) %7.2f ms  -> %6.1f frames/s\n", 1e3 * gl / n, n / gl);
    std::printf("  read-back (bottom-up RGB, as GL holds it) %4.2f ms\n", 1e3 * read / n);
    std::printf("  GL + read-back                        %7.2f ms  -> %6.1f frames/s  (CPU %.2f ms, llvmpipe's threads included)\n",
                1e3 * (gl + read) / n, n / (gl + read), 1e3 * glCpu / n);
    if (!stageOnly) {
    if (std::getenv("SP_BENCH_STRATEGIES")) {
      const char* names[] = {"default", "filtered", "huffman", "rle"};
      for (int strategy = 0; strategy < 4; ++strategy)
        for (int level : {1, 3}) {
          auto t0 = Clock::now();
          size_t bytes = 0;
          for (int k = 0; k < 4; ++k) {
            std::vector<uchar> out;
            cv::imencode(".png", lastImage, out, {cv::IMWRITE_PNG_COMPRESSION, level, cv::IMWRITE_PNG_STRATEGY, strategy});
            bytes += out.size();
          }
          std::printf("  PNG level %d strategy %-8s %7.2f ms %8zu KB\n", level, names[strategy], 1e3 * since(t0) / 4, bytes / 4 / 1024);
        }
    }
    std::printf("  PNG libpng (OpenCV, before) level 1    %7.2f ms  %8zu KB\n", 1e3 * libpngSeconds, libpngBytes / 1024);
    std::printf("  PNG libdeflate level 1 (before igzip)  %7.2f ms  %8zu KB  (%.1fx libpng's speed)\n",
                1e3 * libdeflateOneSeconds, libdeflateOneBytes / 1024, libpngSeconds / libdeflateOneSeconds);
    for (auto& [level, seconds] : encodeSeconds)
      std::printf("  PNG %-10s level %d                 %7.2f ms  %8zu KB  (%.1fx libpng's speed, %.2fx libdeflate's "
                  "level 1)\n", level == 1 ? "igzip" : "libdeflate", level, 1e3 * seconds, encodeBytes[level] / 1024,
                  libpngSeconds / seconds, libdeflateOneSeconds / seconds);
    std::printf("  floor (clear+read+PNG %d+write)        %7.2f ms  -> %6.1f frames/s\n", scene.render.pngCompression,
                1e3 * floorSeconds, 1 / floorSeconds);
    }

    std::vector<long> stagePicks = spreadFrames(frames.size(), 3 * frameCount);
    for (int jobs : {1, 2}) {
      if (stageOnly && jobs == 1) continue;
      double wallBefore = 0;
      for (bool libpng : {true, false}) {
        if (stageOnly && libpng) continue;
        sp::FramePoolOptions options;
        options.jobs = jobs;
        options.backend = backend;
        options.pngCompression = scene.render.pngCompression;
        if (libpng) {
          int level = options.pngCompression;
          options.makeEncoder = [level] { return [level](const cv::Mat& m) { return libpngEncode(m, level); }; };
        }
        sp::FrameSink sink = [&](long index, const std::string& png, const cv::Mat&) {
          return fs.writeFileAtomicUnsynced(tempDir + "/" + std::to_string(index) + ".png", png);  // as the stage
        };
        sp::FramePoolTimings t;
        auto t0 = Clock::now();
        double cpu0 = cpuSeconds();
        if (auto s = sp::renderFramePool(scene, *assets, frames, stagePicks, options, sink, nullptr, &t); !s.isOk())
          return fail(s);
        double wall = since(t0), cpu = cpuSeconds() - cpu0;
        if (libpng) wallBefore = wall;
        double m = static_cast<double>(stagePicks.size());
        const unsigned cores = std::thread::hardware_concurrency();
        const double steadyCpu = std::max(1e-9, cpu - setupCpu);  // one render thread at -j 1 and -j 2
        std::printf("  whole stage -j %d, %-21s %6.1f frames/s%s  CPU %5.1f ms/frame -> <= %5.1f frames/s on %d idle cores  "
                    "(setup taken out: %5.1f ms -> <= %5.1f frames/s)  "
                    "[per frame, thread-summed: GL %.1f, read %.1f, PNG %.1f, write %.1f ms; incl. context start]\n",
                    jobs, libpng ? "libpng (before):" : "libdeflate (now):", m / wall,
                    libpng || wallBefore <= 0 ? "       " : ("  " + std::to_string(wallBefore / wall).substr(0, 4) + "x").c_str(),
                    1e3 * cpu / m, cores * m / cpu, cores, 1e3 * steadyCpu / m, cores * m / steadyCpu,
                    1e3 * t.gl / m, 1e3 * t.readBack / m, 1e3 * t.encode / m, 1e3 * t.write / m);
      }
    }
  }
  std::printf("\nload average at the end: %s (figures above are only comparable on an idle machine)\n",
              loadAverage().c_str());
  std::filesystem::remove_all(tempDir);
  return 0;
}
