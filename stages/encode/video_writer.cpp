#include "stages/encode/video_writer.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "pipeline/file_system.h"
#include "pipeline/quiet_stderr.h"

namespace sp {

namespace {

// Frames the file really holds, counted by decoding it.
int countFrames(const std::string& path) {
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  if (!capture.isOpened()) return 0;
  int n = 0;
  cv::Mat frame;
  while (capture.read(frame)) ++n;
  return n;
}

}  // namespace

StatusOr<EncodeResult> encodeVideo(const std::vector<std::string>& framePaths, const std::string& path,
                                   double fps, int maxWidth) {
  if (framePaths.empty()) return Status::failed("no frames to encode into " + path);
  cv::Mat first = cv::imread(framePaths.front(), cv::IMREAD_COLOR);
  if (first.empty()) return Status::ioError("cannot read frame " + framePaths.front());
  cv::Size size = first.size();
  if (maxWidth > 0 && size.width > maxWidth)
    size = cv::Size(maxWidth, (size.height * maxWidth / size.width) & ~1);

  std::string temp = path + kTempMarker + std::to_string(::getpid()) + ".mp4";
  struct Candidate {
    const char* fourcc;
    const char* codec;
  };
  const std::vector<Candidate> candidates{{"avc1", "h264"}, {"mp4v", "mpeg4"}};
  EncodeResult result;
  cv::VideoWriter writer;
  QuietStderr quiet;  // FFmpeg and OpenCV print notes about tags and codecs while opening
  for (auto& c : candidates) {
    const char* f = c.fourcc;
    if (writer.open(temp, cv::CAP_FFMPEG, cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]), fps, size, true)) {
      result.codec = c.codec;
      break;
    }
  }
  if (!writer.isOpened()) {
    std::remove(temp.c_str());
    return Status::failed("no video encoder could be opened for " + path);
  }
  if (result.codec != "h264")
    result.warning = "H.264 (avc1) could not be opened; wrote MPEG-4 Part 2 instead, which some players and "
                     "browsers do not play";
  for (auto& framePath : framePaths) {
    cv::Mat frame = cv::imread(framePath, cv::IMREAD_COLOR);
    if (frame.empty()) {
      writer.release();
      std::remove(temp.c_str());
      return Status::ioError("cannot read frame " + framePath);
    }
    if (frame.size() != first.size()) {
      writer.release();
      std::remove(temp.c_str());
      return Status::failed("frame " + framePath + " has a different size from the first frame");
    }
    if (frame.size() != size) cv::resize(frame, frame, size, 0, 0, cv::INTER_AREA);
    writer.write(frame);
  }
  writer.release();
  result.frames = countFrames(temp);
  if (result.frames != static_cast<int>(framePaths.size())) {
    std::remove(temp.c_str());
    return Status::failed("the encoder wrote " + std::to_string(result.frames) + " of " +
                          std::to_string(framePaths.size()) + " frames to " + path);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    return Status::ioError("cannot rename the video into " + path);
  }
  return result;
}

}  // namespace sp
