// Writes a frame sequence to MP4 files with OpenCV's VideoWriter, checking that every frame
// landed. The preferred route is OpenCV's GStreamer backend with x264enc, the one route
// through OpenCV 4.6 that takes encoder settings: the scene's quality (as x264's constant
// rate factor), a speed preset per target and a fixed thread count, so the bytes depend only
// on the frames. When that cannot be opened, OpenCV's FFmpeg backend writes H.264 at its fixed
// defaults, and failing that MPEG-4 Part 2; both fallbacks say so in a warning.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/status.h"

namespace cv {
class Mat;
}

namespace sp {

class WrittenFrames;

// One way of writing the video, in the order they are tried.
enum class VideoBackend {
  kGstreamerX264,  // OpenCV + GStreamer x264enc: quality applied, reproducible bytes
  kFfmpegH264,     // OpenCV + FFmpeg, fourcc avc1: quality ignored (OpenCV 4.6 passes no options)
  kFfmpegMpeg4,    // OpenCV + FFmpeg, fourcc mp4v: MPEG-4 Part 2, which browsers do not play
};

// x264's speed presets for the film and the preview. At the film's crf 14 on the bridge,
// `veryfast` gave 45.46 dB PSNR against `faster`'s 45.48 (FFmpeg's psnr filter, film against
// frames), in 17 % more bytes and about 40 % less of x264's CPU time (`faster` spends most of
// the difference on trellis quantization): the film looks the same, and a cold build of the
// bridge fits in the film's own 10 s (issue 18). The 480-wide preview is a quick look.
inline constexpr const char* kFilmPreset = "veryfast";
inline constexpr const char* kPreviewPreset = "veryfast";

// A video to write from the frames: its path, when > 0 the width to downscale to, when > 0 a
// quality (1..100) of its own instead of the settings' one, and x264's speed preset.
struct VideoTarget {
  std::string path;
  int maxWidth = 0;
  int quality = 0;
  std::string preset = kFilmPreset;
};

// x264's frame threads for every encode, fixed rather than taken from the machine: x264 gives
// the same bytes for the same frames and thread count, and a different count gives other
// (equally valid) bytes. Three is x264's own choice on two cores (1.5 per core).
inline constexpr int kEncoderThreads = 3;

// How to encode.
struct EncodeSettings {
  double fps = 25;
  int quality = 90;  // 1..100, the scene's video.quality
  // x264's threads: kEncoderThreads for reproducible bytes (encode_bench times other counts).
  int encoderThreads = kEncoderThreads;
  // With more than one thread: x264's sliced threads (each frame cut into that many slices)
  // instead of frame threads. Only for encode_bench, which times them beside frame threads.
  bool slicedThreads = false;
  std::vector<VideoBackend> backends{VideoBackend::kGstreamerX264, VideoBackend::kFfmpegH264,
                                     VideoBackend::kFfmpegMpeg4};
  // When set, draws on each frame (index from 0, BGR at the frames' size) before it is encoded.
  std::function<void(int, cv::Mat&)> overlay;
  // When set, frames whose pixels it holds (the render stage of this build wrote them) are
  // taken from it instead of being decoded: the same pixels, without inflating the PNGs.
  WrittenFrames* writtenFrames = nullptr;
};

// How one video's encode went.
struct EncodeResult {
  std::string path;
  std::string codec;    // "h264" or "mpeg4"
  std::string encoder;  // the route taken, e.g. "x264enc (GStreamer)"
  int crf = -1;         // the constant rate factor applied, -1 when the route takes none
  std::string preset;   // x264's speed preset applied, empty when the route takes none
  int width = 0;
  int height = 0;
  int frames = 0;       // frames the written file holds (countFrames)
  std::string warning;  // set when the encoder fell back
};

// x264's constant rate factor for a quality of 1..100: 100 -> 10 (visually lossless), 90 -> 14,
// 50 -> 30, 1 -> 50 (x264enc's coarsest).
int crfForQuality(int quality);

// Shrinks `frame` to width x height (no larger in either dimension) for a smaller target: halved by
// averaging 2x2 pixels while it stays at least twice the target's width, then bilinear for the
// last step of under 2x, which stays close to an area average. At 1280x720 -> 480x270 this
// takes about a sixth of cv::INTER_AREA's time, which is slow at ratios that are not whole
// numbers (encode_bench prints both).
void shrinkFrame(const cv::Mat& frame, int width, int height, cv::Mat& out);

// Whether `name` is one of x264's speed presets (ultrafast ... placebo).
bool isX264Preset(const std::string& name);

// Frames the video file holds: its video track's sample count, or where that table cannot be
// read, counted by decoding (0 when it does not open).
int countFrames(const std::string& path);
// Clears the muxer's wall-clock times in the MP4 file (see mp4_times.h), so equal inputs give
// equal bytes.
Status clearMp4TimesInFile(const std::string& path);
// A path as a quoted GStreamer property value.
std::string gstreamerQuoted(const std::string& path);

// Encodes the PNG frames (all the same size) into every target at once, reading each frame
// once. Each video is written to a temporary name, its header times are cleared (see
// mp4_times.h) and it is renamed into place; on any failure no target is left half written.
// Fails (never writes nothing silently) when no backend opens or a file holds fewer frames than
// given. `onFrame(done)` is called after each frame; `stop()` returning true ends the encode as
// interrupted.
StatusOr<std::vector<EncodeResult>> encodeVideos(const std::vector<std::string>& framePaths,
                                                 const std::vector<VideoTarget>& targets,
                                                 const EncodeSettings& settings,
                                                 const std::function<void(int)>& onFrame = nullptr,
                                                 const std::function<bool()>& stop = nullptr);

}  // namespace sp
