// encode_bench: the encode stage's video writing (encodeVideos: the film at the scene's quality
// and the 480-wide preview, in one pass over the PNG frames) beside FFmpeg's command line
// encoding the same frames to the same two files at the same presets (kFilmPreset and
// kPreviewPreset) and crfs, in one
// run, after timing the preview's shrink (shrinkFrame) beside cv::INTER_AREA on one frame. Prints seconds and the ratio, and the CPU seconds each took (on a busy machine the
// wall ratio also measures how many threads each side has to claim cores with); with --runs
// above 1 the runs alternate and the best of each is summarised. Asserts nothing.
//
//   encode_bench --frames OUT/SCENE [--quality 90] [--runs 1] [--threads 1,2s] [--same-bytes 10]
// (--threads: the x264 thread counts to time, "2s" for 2 sliced threads; the stage uses
// kEncoderThreads. --same-bytes N: afterwards each thread count encodes N more times and the
// distinct films and previews, by SHA-256, are counted.)
// where OUT/SCENE is a built scene's output folder (frames/00001.png ...).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>
#include <sys/resource.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/file_system.h"
#include "pipeline/hash.h"
#include "stages/encode/video_writer.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string loadAverage() {
  std::string text = "?";
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    char buffer[64] = {0};
    if (std::fgets(buffer, sizeof buffer, f)) text = std::string(buffer, std::strcspn(buffer, "\n"));
    std::fclose(f);
  }
  return text;
}

// CPU seconds (user + system) of this process, or of its finished children.
double cpuSeconds(int who) {
  rusage usage{};
  getrusage(who, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// One way of threading x264: a count, sliced or frame threads.
struct Threads {
  int count = 1;
  bool sliced = false;
  std::string name() const {
    return std::to_string(count) + (sliced ? " sliced" : count == 1 ? "       " : " frame ") + (count == 1 ? " thread " : " threads");
  }
};

long fileSize(const std::string& path) {
  std::error_code error;
  auto size = std::filesystem::file_size(path, error);
  return error ? -1 : static_cast<long>(size);
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir;
  int quality = 90, runs = 1, sameBytes = 0;
  std::vector<Threads> threadCounts{{sp::kEncoderThreads, false}, {2, true}};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--quality")) quality = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--same-bytes")) sameBytes = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) {
      threadCounts.clear();
      for (const char* p = argv[i + 1]; *p;) {
        Threads t{std::atoi(p), false};
        while (*p && *p != ',') t.sliced |= *p++ == 's';
        threadCounts.push_back(t);
        if (*p == ',') ++p;
      }
    }
  }
  if (dir.empty()) {
    std::fprintf(stderr, "usage: encode_bench --frames OUT/SCENE [--quality 90] [--runs 1]\n");
    return 2;
  }
  std::vector<std::string> frames;
  for (int n = 1;; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%05d.png", n);
    if (!std::filesystem::exists(dir + name)) break;
    frames.push_back(dir + name);
  }
  if (frames.empty()) {
    std::fprintf(stderr, "encode_bench: no frames in %s/frames\n", dir.c_str());
    return 1;
  }
  std::string temp = (std::filesystem::temp_directory_path() / ("encode_bench_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(temp);
  const int filmCrf = sp::crfForQuality(quality), previewCrf = sp::crfForQuality(60);
  std::printf("encode_bench: %zu frames of %s, film crf %d preset %s + 480-wide preview crf %d preset %s, "
              "%u cores, load average %s\n",
              frames.size(), dir.c_str(), filmCrf, sp::kFilmPreset, previewCrf, sp::kPreviewPreset, std::thread::hardware_concurrency(),
              loadAverage().c_str());

  // The preview's shrink beside OpenCV's area resize, on the middle frame.
  {
    const cv::Mat frame = cv::imread(frames[frames.size() / 2], cv::IMREAD_COLOR);
    const int width = 480, height = (frame.rows * width / frame.cols) & ~1;
    cv::Mat out;
    auto msPerFrame = [&](auto shrink) {
      shrink();
      auto t0 = Clock::now();
      for (int i = 0; i < 100; ++i) shrink();
      return 1e3 * since(t0) / 100;
    };
    const double ours = msPerFrame([&] { sp::shrinkFrame(frame, width, height, out); });
    const double area = msPerFrame([&] { cv::resize(frame, out, cv::Size(width, height), 0, 0, cv::INTER_AREA); });
    std::printf("  preview shrink %dx%d -> %dx%d: shrinkFrame %.2f ms, cv::INTER_AREA %.2f ms a frame (%.1fx)\n",
                frame.cols, frame.rows, width, height, ours, area, area / ours);
  }

  double bestFfmpeg = 1e30;
  std::vector<double> best(threadCounts.size(), 1e30);
  for (int run = 0; run < runs; ++run) {
    std::vector<double> ours, oursCpu;
    std::vector<long> filmBytes, previewBytes;
    std::string encoder;
    for (const Threads& threads : threadCounts) {
      sp::EncodeSettings settings;
      settings.fps = 25;
      settings.quality = quality;
      settings.encoderThreads = threads.count;
      settings.slicedThreads = threads.sliced;
      auto t0 = Clock::now();
      double cpu0 = cpuSeconds(RUSAGE_SELF);
      auto videos = sp::encodeVideos(frames, {{temp + "/film.mp4", 0, 0, sp::kFilmPreset}, {temp + "/preview.mp4", 480, 60, sp::kPreviewPreset}}, settings);
      ours.push_back(since(t0));
      oursCpu.push_back(cpuSeconds(RUSAGE_SELF) - cpu0);
      if (!videos.isOk()) {
        std::fprintf(stderr, "encode_bench: %s\n", videos.status().message().c_str());
        return 1;
      }
      encoder = videos->front().encoder;
      filmBytes.push_back(fileSize(temp + "/film.mp4"));
      previewBytes.push_back(fileSize(temp + "/preview.mp4"));
    }
    auto tc = Clock::now();
    int counted = sp::countFrames(temp + "/film.mp4");
    double counting = since(tc);
    // FFmpeg decodes the PNGs once and writes both files, with its default threads.
    std::string command = "ffmpeg -nostdin -y -loglevel error -framerate 25 -i '" + dir +
                          "/frames/%05d.png' -map 0 -c:v libx264 -preset " + sp::kFilmPreset + " -crf " + std::to_string(filmCrf) +
                          " -pix_fmt yuv420p -movflags +faststart '" + temp +
                          "/ffmpeg-film.mp4' -map 0 -vf scale=640:-2:flags=area,scale=480:-2:flags=bilinear -c:v libx264 -preset " + sp::kPreviewPreset + " -crf " +
                          std::to_string(previewCrf) + " -pix_fmt yuv420p -movflags +faststart '" + temp +
                          "/ffmpeg-preview.mp4'";
    auto t1 = Clock::now();
    double childCpu0 = cpuSeconds(RUSAGE_CHILDREN);
    int rc = std::system(command.c_str());
    double ffmpeg = since(t1), ffmpegCpu = cpuSeconds(RUSAGE_CHILDREN) - childCpu0;
    if (rc != 0) {
      std::fprintf(stderr, "encode_bench: ffmpeg failed (%d): %s\n", rc, command.c_str());
      return 1;
    }
    std::printf("  run %d: ffmpeg CLI (libx264, its threads)     %6.2f s (CPU %6.2f s)  film %6ld KB, preview %5ld KB\n",
                run + 1, ffmpeg, ffmpegCpu, fileSize(temp + "/ffmpeg-film.mp4") / 1024,
                fileSize(temp + "/ffmpeg-preview.mp4") / 1024);
    for (size_t k = 0; k < threadCounts.size(); ++k)
      std::printf("         encodeVideos, %s, %s %6.2f s (CPU %6.2f s)  film %6ld KB, preview %5ld KB  -> "
                  "%.2fx ffmpeg's time, %.2fx its CPU\n",
                  encoder.c_str(), threadCounts[k].name().c_str(), ours[k], oursCpu[k],
                  filmBytes[k] / 1024, previewBytes[k] / 1024, ours[k] / ffmpeg, oursCpu[k] / ffmpegCpu);
    std::printf("         countFrames on the film (the check that every frame landed): %.3f s (%d frames)\n", counting,
                counted);
    bestFfmpeg = std::min(bestFfmpeg, ffmpeg);
    for (size_t k = 0; k < threadCounts.size(); ++k) best[k] = std::min(best[k], ours[k]);
    std::printf("         load average now %s\n", loadAverage().c_str());
  }
  if (runs > 1) {
    std::printf("  best of %d: ffmpeg CLI %.2f s", runs, bestFfmpeg);
    for (size_t k = 0; k < threadCounts.size(); ++k)
      std::printf(" | %s %.2f s (%.2fx)", threadCounts[k].name().c_str(), best[k], best[k] / bestFfmpeg);
    std::printf("\n");
  }
  // Reproducibility: the same frames encoded again and again, the distinct outputs counted.
  for (const Threads& threads : threadCounts) {
    if (sameBytes <= 0) break;
    sp::EncodeSettings settings;
    settings.fps = 25;
    settings.quality = quality;
    settings.encoderThreads = threads.count;
    settings.slicedThreads = threads.sliced;
    std::vector<std::string> films, previews;
    sp::RealFileSystem fs;
    for (int n = 0; n < sameBytes; ++n) {
      auto videos = sp::encodeVideos(frames, {{temp + "/film.mp4", 0, 0, sp::kFilmPreset}, {temp + "/preview.mp4", 480, 60, sp::kPreviewPreset}}, settings);
      if (!videos.isOk()) {
        std::fprintf(stderr, "encode_bench: %s\n", videos.status().message().c_str());
        return 1;
      }
      for (auto [path, list] : {std::make_pair(temp + "/film.mp4", &films), std::make_pair(temp + "/preview.mp4", &previews)}) {
        std::string digest = sp::sha256Hex(*fs.readFile(path));
        if (std::find(list->begin(), list->end(), digest) == list->end()) list->push_back(digest);
      }
    }
    std::printf("  %s: %d encodes gave %zu distinct film%s (%s...) and %zu distinct preview%s; load average %s\n",
                threads.name().c_str(), sameBytes, films.size(), films.size() == 1 ? "" : "s",
                films.front().substr(0, 12).c_str(), previews.size(), previews.size() == 1 ? "" : "s",
                loadAverage().c_str());
  }
  std::filesystem::remove_all(temp);
  return 0;
}
