// Captions drawn into the frames (video.captions: burn): each line is laid out once by Pango
// (shaped by HarfBuzz, in Noto Sans CJK from fonts-noto-cjk), drawn by Cairo, and blended into
// the frames it covers, centred low on the screen.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/scene_model.h"
#include "pipeline/status.h"

namespace sp {

// The font asked of fontconfig for captions.
inline constexpr const char* kCaptionFont = "Noto Sans CJK SC Bold";

class CaptionBurner {
 public:
  // Lays out every caption for frames of width x height. Fails when a line holds a character
  // no installed font can draw (Debian: fonts-noto-cjk).
  static StatusOr<std::unique_ptr<CaptionBurner>> make(const std::vector<Caption>& captions, int width, int height);

  // Blends the caption showing at `seconds` (if any) into the BGR frame.
  void draw(double seconds, cv::Mat& frame) const;

  // The caption image of line i: premultiplied BGRA, and where its top-left corner goes.
  const cv::Mat& image(size_t i) const { return lines_[i].image; }
  cv::Point origin(size_t i) const { return lines_[i].origin; }

 private:
  struct Line {
    double start = 0, end = 0;
    cv::Mat image;  // CV_8UC4, premultiplied alpha
    cv::Point origin;
  };
  std::vector<Line> lines_;
};

}  // namespace sp
