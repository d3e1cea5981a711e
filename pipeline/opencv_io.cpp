#include "pipeline/opencv_io.h"

#include "pipeline/module_loader.h"
#include "pipeline/opencv_io_table.h"

namespace sp::opencv_io {
namespace {

// The module's table, loaded once (pipeline/module_loader.h). An exception here would be caught
// by the callers that turn OpenCV's exceptions into "not a readable image", blaming the user's
// file for the install; the loader ends the process instead.
const Table& table() {
  static const Table* loaded = static_cast<const Table*>(
      loadModuleTable("libsp_opencv_io.so", "sp_opencv_io_table", SP_OPENCV_IO_MODULE,
                      "reads and writes image and video files"));
  return *loaded;
}

}  // namespace

cv::Mat imdecode(cv::InputArray encoded, int flags) { return table().imdecode(encoded, flags); }

bool imencode(const std::string& extension, cv::InputArray image, std::vector<unsigned char>& encoded,
              const std::vector<int>& params) {
  return table().imencode(extension, image, encoded, params);
}

bool imwrite(const std::string& path, cv::InputArray image, const std::vector<int>& params) {
  return table().imwrite(path, image, params);
}

std::unique_ptr<VideoWriter> openVideoWriter(const std::string& target, int apiPreference, int fourcc, double fps,
                                             const cv::Size& size, bool isColor) {
  return table().openVideoWriter(target, apiPreference, fourcc, fps, size, isColor);
}

int countFramesByDecoding(const std::string& path, int apiPreference) {
  return table().countFramesByDecoding(path, apiPreference);
}

}  // namespace sp::opencv_io
