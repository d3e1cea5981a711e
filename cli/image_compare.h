// Image comparison for golden tests and `shadowplay compare`: PSNR, SSIM (OpenCV's quality
// module), the largest channel difference and the share of pixels over a threshold.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "pipeline/status.h"

namespace sp {

// When two images count as the same.
struct CompareTolerance {
  double minPsnr = 40;        // dB
  double minSsim = 0.98;      // mean over channels
  int threshold = 16;         // a pixel "differs" when a channel differs by more than this
  double maxShareOver = 0.001;  // largest allowed share of differing pixels
};

// How two images differ.
struct ImageDiff {
  double psnr = 0;        // dB; infinity when identical
  double ssim = 0;
  int maxChannelDiff = 0;
  double shareOver = 0;   // share of pixels with a channel difference over the threshold
  bool within = false;    // all tolerances met
};

// Compares two 8-bit images of the same size; `diffImage`, when given, receives the
// absolute difference amplified (x8) so small changes show.
StatusOr<ImageDiff> compareImages(const cv::Mat& a, const cv::Mat& b, const CompareTolerance& tolerance,
                                  cv::Mat* diffImage = nullptr);

// Compares two image files, or two folders of PNG frames (by name; the worst frame counts).
// Bad input (unreadable file, size mismatch, a frame missing on one side) is a usage-free
// kBadInput status. Writes the diff image (of the worst frame) to `diffPath` when not empty.
StatusOr<ImageDiff> comparePaths(const std::string& a, const std::string& b, const CompareTolerance& tolerance,
                                 const std::string& diffPath, std::string* worstFrame = nullptr);

}  // namespace sp
