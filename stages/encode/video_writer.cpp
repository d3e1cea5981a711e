#include "stages/encode/video_writer.h"

#include <unistd.h>

#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <cstdio>
#include <fstream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "formats/frame_png.h"
#include "pipeline/file_system.h"
#include "pipeline/opencv_io.h"
#include "pipeline/quiet_stderr.h"
#include "stages/encode/mp4_times.h"

namespace sp {

namespace {

// The GStreamer pipeline behind OpenCV's appsrc: x264 at a constant rate factor, High
// profile, yuv420p, the index at the front so browsers can start playing before the whole
// file has arrived. `vbv-buf-capacity=0` switches x264's VBV off: with `pass=qual`, x264enc
// otherwise caps the rate at its `bitrate` property (2 Mbit/s), so the crf did not hold, and
// that cap's rate control is what made threaded encodes vary between runs (issue 18: with it,
// 3 frame threads gave a different film each run; without it, the same bytes every run:
// `encode_bench --threads 1,3 --same-bytes 6`). The macroblock tree stays off: with it on,
// repeated encodes in one process gave different previews even with one thread. A short
// lookahead (10 frames, not 40) keeps the flush on Ctrl-C short: releasing the writer encodes
// what x264 holds.
std::string x264Pipeline(const std::string& path, int crf, const std::string& preset, int threads, bool sliced) {
  return "appsrc ! videoconvert ! video/x-raw,format=I420 ! x264enc pass=qual quantizer=" + std::to_string(crf) +
         " vbv-buf-capacity=0 speed-preset=" + preset + " threads=" + std::to_string(threads) +
         (sliced ? " sliced-threads=true" : "") +
         " mb-tree=false rc-lookahead=10 ! video/x-h264,profile=high ! mp4mux faststart=true ! filesink location=" +
         gstreamerQuoted(path);
}

// One frame as BGR: the pixels `written` holds for the file as it is now, else the file
// decoded (decodeFrameBgr); empty when unreadable.
cv::Mat readFrame(const std::string& path, FramePngReader& reader, WrittenFrames* written) {
  RealFileSystem fs;
  if (written != nullptr)
    if (std::optional<FileStat> stat = fs.statFile(path))
      if (std::optional<FramePixels> pixels = written->take(path, *stat)) return bgrFromPixels(*pixels);
  auto bytes = fs.readFile(path);
  return bytes.isOk() ? decodeFrameBgr(*bytes, reader) : cv::Mat();
}

// Decodes the frames in film order on a thread of its own, up to `depth` ahead of the
// encoder, so PNG decoding overlaps with encoding.
class FrameReadAhead {
 public:
  FrameReadAhead(const std::vector<std::string>& paths, size_t from, size_t depth, WrittenFrames* written)
      : paths_(paths), next_(from), depth_(depth), written_(written), thread_([this] { readAll(); }) {}
  ~FrameReadAhead() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  FrameReadAhead(const FrameReadAhead&) = delete;
  FrameReadAhead& operator=(const FrameReadAhead&) = delete;

  // The next frame in order; empty when it could not be read.
  cv::Mat next() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !ready_.empty(); });
    cv::Mat frame = std::move(ready_.front());
    ready_.pop_front();
    changed_.notify_all();
    return frame;
  }

 private:
  void readAll() {
    for (size_t i = next_; i < paths_.size(); ++i) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return stop_ || ready_.size() < depth_; });
        if (stop_) return;
      }
      cv::Mat frame = readFrame(paths_[i], reader_, written_);
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(std::move(frame));
      changed_.notify_all();
    }
  }

  const std::vector<std::string>& paths_;
  size_t next_, depth_;
  WrittenFrames* written_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<cv::Mat> ready_;
  FramePngReader reader_;  // the read-ahead thread's own
  bool stop_ = false;
  std::thread thread_;  // last: starts once the members above exist
};

// Opens `writer` on the first backend that works; fills codec, encoder, crf and warning.
bool openFirst(std::unique_ptr<opencv_io::VideoWriter>& writer, const std::string& temp, const cv::Size& size, const EncodeSettings& settings,
               int quality, const std::string& preset, EncodeResult& result) {
  QuietStderr quiet;  // GStreamer, FFmpeg and OpenCV print notes about elements, tags and codecs
  // OpenCV's FFmpeg writer with one fourcc; it takes no encoder settings.
  auto openFfmpeg = [&](const char* f, const char* codec, const char* encoder, const char* warning) {
    writer = opencv_io::openVideoWriter(temp, cv::CAP_FFMPEG, opencv_io::fourcc(f[0], f[1], f[2], f[3]), settings.fps,
                                        size, true);
    if (writer == nullptr) return false;
    result.codec = codec;
    result.encoder = encoder;
    result.warning = warning;
    return true;
  };
  for (VideoBackend backend : settings.backends) {
    switch (backend) {
      case VideoBackend::kGstreamerX264: {
        int crf = crfForQuality(quality);
        writer = opencv_io::openVideoWriter(x264Pipeline(temp, crf, preset, settings.encoderThreads, settings.slicedThreads),
                                            cv::CAP_GSTREAMER, 0, settings.fps, size, true);
        if (writer != nullptr) {
          result.codec = "h264";
          result.encoder = "x264enc (GStreamer)";
          result.crf = crf;
          result.preset = preset;
          return true;
        }
        break;
      }
      case VideoBackend::kFfmpegH264:
        if (openFfmpeg("avc1", "h264", "libx264 (FFmpeg)",
                       "GStreamer's x264enc could not be opened (Debian: gstreamer1.0-plugins-ugly and "
                       "gstreamer1.0-plugins-good); wrote H.264 at FFmpeg's default quality, so video.quality "
                       "was not applied and the bytes may differ between builds"))
          return true;
        break;
      case VideoBackend::kFfmpegMpeg4:
        if (openFfmpeg("mp4v", "mpeg4", "mpeg4 (FFmpeg)",
                       "H.264 could not be opened; wrote MPEG-4 Part 2 instead, which some players and "
                       "browsers do not play, and video.quality was not applied"))
          return true;
        break;
    }
  }
  return false;
}

// One target being written.
struct OpenVideo {
  EncodeResult result;
  std::string temp;
  cv::Size size;
  std::unique_ptr<opencv_io::VideoWriter> writer;  // null until opened
  cv::Mat shrunk;  // the frame at this size, when it is smaller than the frames
};

}  // namespace

int countFrames(const std::string& path) {
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return 0;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    auto samples = mp4VideoSamples(buffer.str());
    if (samples.isOk()) return static_cast<int>(*samples);
  }
  // Not an MP4 sample table we can read: count by decoding.
  return opencv_io::countFramesByDecoding(path, cv::CAP_FFMPEG);
}

// Clears the muxer's wall-clock times in the file, so equal frames give equal bytes.
Status clearMp4TimesInFile(const std::string& path) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::ioError("cannot read back the video " + path);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    bytes = buffer.str();
  }
  auto changed = clearMp4Times(bytes);
  if (!changed.isOk()) return Status::failed("the encoder wrote a malformed MP4: " + changed.status().message());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) return Status::ioError("cannot write the video " + path);
  return Status::ok();
}

std::string gstreamerQuoted(const std::string& path) {
  std::string out = "\"";
  for (char c : path) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void shrinkFrame(const cv::Mat& frame, int width, int height, cv::Mat& out) {
  cv::Mat halved = frame;
  while (halved.cols >= 2 * width && halved.rows >= 2 * height) {
    cv::Mat next;
    cv::resize(halved, next, cv::Size(halved.cols / 2, halved.rows / 2), 0, 0, cv::INTER_AREA);  // 2x2 means
    halved = next;
  }
  if (halved.cols == width && halved.rows == height)
    halved.copyTo(out);
  else
    cv::resize(halved, out, cv::Size(width, height), 0, 0, cv::INTER_LINEAR);
}

bool isX264Preset(const std::string& name) {
  for (const char* preset : {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower",
                             "veryslow", "placebo"})
    if (name == preset) return true;
  return false;
}

int crfForQuality(int quality) {
  int q = quality < 1 ? 1 : (quality > 100 ? 100 : quality);
  return static_cast<int>(std::lround(50.0 - 40.0 * (q - 1) / 99.0));
}

StatusOr<std::vector<EncodeResult>> encodeVideos(const std::vector<std::string>& framePaths,
                                                 const std::vector<VideoTarget>& targets,
                                                 const EncodeSettings& settings,
                                                 const std::function<void(int)>& onFrame,
                                                 const std::function<bool()>& stop) {
  if (targets.empty()) return std::vector<EncodeResult>{};
  if (framePaths.empty()) return Status::failed("no frames to encode into " + targets.front().path);
  FramePngReader firstReader;
  cv::Mat first = readFrame(framePaths.front(), firstReader, settings.writtenFrames);
  if (first.empty()) return Status::ioError("cannot read frame " + framePaths.front());

  std::vector<std::unique_ptr<OpenVideo>> videos;
  auto abandon = [&videos](Status status) -> Status {
    for (auto& v : videos) {
      if (v->writer) v->writer->release();
      std::remove(v->temp.c_str());
    }
    return status;
  };
  for (auto& target : targets) {
    auto v = std::make_unique<OpenVideo>();
    v->size = first.size();
    if (target.maxWidth > 0 && v->size.width > target.maxWidth)
      v->size = cv::Size(target.maxWidth, (v->size.height * target.maxWidth / v->size.width) & ~1);
    v->temp = target.path + kTempMarker + std::to_string(::getpid()) + ".mp4";
    v->result.path = target.path;
    v->result.width = v->size.width;
    v->result.height = v->size.height;
    int quality = target.quality > 0 ? target.quality : settings.quality;
    if (!isX264Preset(target.preset))
      return abandon(Status::failed("'" + target.preset + "' is not one of x264's speed presets, for " + target.path));
    bool opened = openFirst(v->writer, v->temp, v->size, settings, quality, target.preset, v->result);
    videos.push_back(std::move(v));
    if (!opened) return abandon(Status::failed("no video encoder could be opened for " + target.path));
  }

  int done = 0;
  FrameReadAhead reader(framePaths, 1, 4, settings.writtenFrames);
  for (auto& framePath : framePaths) {
    if (stop && stop()) return abandon(Status::interrupted("encode: interrupted"));
    cv::Mat frame = done == 0 ? first : reader.next();
    if (frame.empty()) return abandon(Status::ioError("cannot read frame " + framePath));
    if (frame.size() != first.size())
      return abandon(Status::failed("frame " + framePath + " has a different size from the first frame"));
    if (settings.overlay) settings.overlay(done, frame);
    for (auto& v : videos) {
      if (frame.size() == v->size) {
        v->writer->write(frame);
      } else {
        shrinkFrame(frame, v->size.width, v->size.height, v->shrunk);
        v->writer->write(v->shrunk);
      }
    }
    ++done;
    if (onFrame) onFrame(done);
  }
  {
    QuietStderr quiet;  // GStreamer reports the end of the stream
    for (auto& v : videos) v->writer->release();
  }

  std::vector<EncodeResult> results;
  for (auto& v : videos) {
    v->result.frames = countFrames(v->temp);
    if (v->result.frames != static_cast<int>(framePaths.size()))
      return abandon(Status::failed("the encoder wrote " + std::to_string(v->result.frames) + " of " +
                                    std::to_string(framePaths.size()) + " frames to " + v->result.path));
    Status cleared = clearMp4TimesInFile(v->temp);
    if (!cleared.isOk()) return abandon(cleared);
  }
  for (auto& v : videos) {
    if (std::rename(v->temp.c_str(), v->result.path.c_str()) != 0)
      return abandon(Status::ioError("cannot rename the video into " + v->result.path));
    results.push_back(v->result);
  }
  return results;
}

}  // namespace sp
