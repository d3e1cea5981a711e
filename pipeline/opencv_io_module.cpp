// The module libsp_opencv_io.so: OpenCV's imgcodecs and videoio behind opencv_io_table.h.
// Only pipeline/opencv_io.cpp loads it (dlopen), so only a process that reads or writes an
// image or a video file loads those libraries.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "pipeline/opencv_io_table.h"

namespace sp::opencv_io {
namespace {

class OpenCvVideoWriter : public VideoWriter {
 public:
  explicit OpenCvVideoWriter(cv::VideoWriter writer) : writer_(std::move(writer)) {}
  void write(cv::InputArray frame) override { writer_.write(frame); }
  void release() override { writer_.release(); }

 private:
  cv::VideoWriter writer_;
};

// Each passes OpenCV's exceptions on to the caller, as a direct call would.
cv::Mat decode(cv::InputArray encoded, int flags) { return cv::imdecode(encoded, flags); }

bool encode(const std::string& extension, cv::InputArray image, std::vector<unsigned char>& encoded,
            const std::vector<int>& params) {
  return cv::imencode(extension, image, encoded, params);
}

bool write(const std::string& path, cv::InputArray image, const std::vector<int>& params) {
  return cv::imwrite(path, image, params);
}

std::unique_ptr<VideoWriter> openWriter(const std::string& target, int apiPreference, int fourcc, double fps,
                                        const cv::Size& size, bool isColor) {
  cv::VideoWriter writer;
  if (!writer.open(target, apiPreference, fourcc, fps, size, isColor)) return nullptr;
  return std::make_unique<OpenCvVideoWriter>(std::move(writer));
}

int countByDecoding(const std::string& path, int apiPreference) {
  cv::VideoCapture capture(path, apiPreference);
  if (!capture.isOpened()) return 0;
  int n = 0;
  cv::Mat frame;
  while (capture.read(frame)) ++n;
  return n;
}

constexpr Table kTable{decode, encode, write, openWriter, countByDecoding};

}  // namespace
}  // namespace sp::opencv_io

extern "C" __attribute__((visibility("default"))) const sp::opencv_io::Table* sp_opencv_io_table() {
  return &sp::opencv_io::kTable;
}
