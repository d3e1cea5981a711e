// OpenCV's file codecs (imgcodecs: image files; videoio: video files), loaded on first use
// from the module libsp_opencv_io.so beside the executable. Linked directly, those two libraries
// bring FFmpeg, GDAL, GDCM and some 240 other libraries into every process's start (0.28 s of
// the 0.33 s that `shadowplay --version` took), whether or not the command reads an image.
// The functions behave as the cv:: functions they are named after (OpenCV's exceptions included);
// a module that cannot be loaded ends the process (exit 127), as a missing library would.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace sp::opencv_io {

// cv::imdecode: the image in `encoded`; an empty Mat when it is not an image OpenCV reads.
cv::Mat imdecode(cv::InputArray encoded, int flags);

// cv::imencode: `image` in the format of `extension` (".png") into `encoded`; false on failure.
bool imencode(const std::string& extension, cv::InputArray image, std::vector<unsigned char>& encoded,
              const std::vector<int>& params = {});

// cv::imwrite: `image` to the file `path`, in the format of its extension; false on failure.
bool imwrite(const std::string& path, cv::InputArray image, const std::vector<int>& params = {});

// A video file being written (cv::VideoWriter).
class VideoWriter {
 public:
  virtual ~VideoWriter() = default;
  // Appends one frame (BGR, the size the writer was opened with).
  virtual void write(cv::InputArray frame) = 0;
  // Finishes the file (what the encoder holds is written out).
  virtual void release() = 0;
};

// cv::VideoWriter::open with these arguments; null when it did not open.
std::unique_ptr<VideoWriter> openVideoWriter(const std::string& target, int apiPreference, int fourcc, double fps,
                                             const cv::Size& size, bool isColor);

// The frames of the video file at `path`, counted by decoding it (cv::VideoCapture with
// `apiPreference`); 0 when it cannot be opened.
int countFramesByDecoding(const std::string& path, int apiPreference);

// cv::VideoWriter::fourcc.
constexpr int fourcc(char c1, char c2, char c3, char c4) {
  return (c1 & 255) + ((c2 & 255) << 8) + ((c3 & 255) << 16) + ((c4 & 255) << 24);
}

}  // namespace sp::opencv_io
