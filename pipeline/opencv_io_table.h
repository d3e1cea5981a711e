// What the module libsp_opencv_io.so hands its loader (pipeline/opencv_io.cpp): one entry per
// function of opencv_io.h. Both sides are built from this header in one build.
#pragma once

#include "pipeline/opencv_io.h"

namespace sp::opencv_io {

struct Table {
  cv::Mat (*imdecode)(cv::InputArray encoded, int flags);
  bool (*imencode)(const std::string& extension, cv::InputArray image, std::vector<unsigned char>& encoded,
                   const std::vector<int>& params);
  bool (*imwrite)(const std::string& path, cv::InputArray image, const std::vector<int>& params);
  std::unique_ptr<VideoWriter> (*openVideoWriter)(const std::string& target, int apiPreference, int fourcc,
                                                  double fps, const cv::Size& size, bool isColor);
  int (*countFramesByDecoding)(const std::string& path, int apiPreference);
};

}  // namespace sp::opencv_io

// The module's one exported symbol: its table.
extern "C" const sp::opencv_io::Table* sp_opencv_io_table();
