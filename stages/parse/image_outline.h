// Traces a cut-out image into outlines: the hide is where alpha >= 0.5 (carved holes, alpha 0,
// do not count), each separate piece's outer contour simplified to within one pixel.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "pipeline/status.h"

namespace sp {

// One piece of hide in an image: its outer contour and where it lies, in image pixels
// (x right, y down from the top-left corner; pixel (i, j) covers [i, i+1] x [j, j+1]).
struct ImagePiece {
  std::vector<Eigen::Vector2d> contour;  // simplified outer contour, px
  double area = 0;                       // px^2 inside the contour (holes included)
  Eigen::Vector2i lo{0, 0}, hi{0, 0};    // bounding box, px (hi exclusive)
};

// What tracing an image found.
struct TracedImage {
  int width = 0, height = 0;          // px
  std::vector<ImagePiece> pieces;     // largest first; empty when the image is fully transparent
};

// Most image pixels traced at 4x sub-pixel precision; larger images trace at 2x or 1x.
inline constexpr double kMaxTracedPixels = 16e6;

// Traces an encoded RGBA image (PNG, ...). Errors (as sentences about `what`, without a
// location): not a readable image, no alpha channel.
StatusOr<TracedImage> traceImage(const std::string& bytes, const std::string& what);

// "3 pieces: 41 x 80 px at (10, 12), ..." for a part that must be one piece.
std::string describePieces(const TracedImage& traced);

}  // namespace sp
