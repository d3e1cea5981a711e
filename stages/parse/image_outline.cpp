#include "stages/parse/image_outline.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/image_header.h"
#include "pipeline/opencv_io.h"
#include "pipeline/quiet_stderr.h"

namespace sp {

namespace {

constexpr double kSimplifyPx = 0.5;  // px: the simplified contour stays within this of the traced one

// Sub-pixel factor: 4, unless the upsampled alpha would exceed kMaxTracedPixels.
int tracingFactor(const cv::Mat& image) {
  double pixels = static_cast<double>(image.total());
  for (int f : {4, 2})
    if (pixels * f * f <= kMaxTracedPixels) return f;
  return 1;
}

// Moves every vertex of a closed polygon `by` outwards along its corner's bisector, so that
// each edge moves by `by` (mitred; a spike's miter is capped at 2 `by`).
std::vector<Eigen::Vector2d> grown(const std::vector<Eigen::Vector2d>& p, double by) {
  size_t n = p.size();
  double twiceArea = 0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d &a = p[i], &b = p[(i + 1) % n];
    twiceArea += a.x() * b.y() - b.x() * a.y();
  }
  double side = twiceArea > 0 ? 1 : -1;  // y down: outward normal of a counter-clockwise edge is (dy, -dx)
  auto normal = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) -> Eigen::Vector2d {
    Eigen::Vector2d d = (b - a).normalized();
    return Eigen::Vector2d(d.y(), -d.x()) * side;
  };
  std::vector<Eigen::Vector2d> out(n);
  for (size_t i = 0; i < n; ++i) {
    Eigen::Vector2d n1 = normal(p[(i + n - 1) % n], p[i]), n2 = normal(p[i], p[(i + 1) % n]);
    Eigen::Vector2d miter = (n1 + n2) / std::max(1.0 + n1.dot(n2), 0.25);
    out[i] = p[i] + by * miter;
  }
  return out;
}

}  // namespace

StatusOr<TracedImage> traceImage(const std::string& bytes, const std::string& what) {
  SP_RETURN_IF_ERROR(checkImagePixels(bytes, what));
  cv::Mat image;
  if (!bytes.empty()) {
    QuietStderr quiet;  // libpng prints its own warnings about a damaged file
    try {
      std::vector<unsigned char> buffer(bytes.begin(), bytes.end());
      image = opencv_io::imdecode(buffer, cv::IMREAD_UNCHANGED);
    } catch (const std::exception&) {
      image.release();
    }
  }
  if (image.empty()) return Status::badInput(what + " is not a readable image");
  if (image.channels() != 4)
    return Status::badInput(what + " has no alpha channel (" + std::to_string(image.channels()) +
                            " channels); a cut-out image must be RGBA: alpha = how much light the hide stops, "
                            "0 where it is carved through");
  cv::Mat alpha;
  cv::extractChannel(image, alpha, 3);
  alpha.convertTo(alpha, CV_32F, image.depth() == CV_16U ? 1.0 / 65535 : 1.0 / 255);
  TracedImage traced;
  traced.width = image.cols;
  traced.height = image.rows;

  // Alpha interpolated between pixel centres, thresholded at 0.5: a sub-pixel boundary.
  int f = tracingFactor(image);
  cv::Mat fine;
  if (f > 1)
    cv::resize(alpha, fine, cv::Size(image.cols * f, image.rows * f), 0, 0, cv::INTER_LINEAR);
  else
    fine = alpha;
  cv::Mat mask = fine >= 0.5f;
  cv::copyMakeBorder(mask, mask, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);  // contours never touch the edge
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  for (const auto& contour : contours) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(contour, simple, kSimplifyPx * f, true);
    ImagePiece piece;
    // A fine pixel's centre (X, Y) (after the 1 px border) lies at ((X - 1 + 0.5) / f, ...) in image px.
    for (const cv::Point& p : simple) piece.contour.emplace_back((p.x - 0.5) / f, (p.y - 0.5) / f);
    // The contour runs through the centres of the hide's boundary pixels (at the fine scale);
    // the hide's edge lies half a fine pixel further out.
    if (piece.contour.size() >= 3) piece.contour = grown(piece.contour, 0.5 / f);
    // Area of the region the contour bounds, in image px: the contour through boundary pixel
    // centres misses half a fine pixel all round.
    double inner = std::abs(cv::contourArea(contour));
    piece.area = (inner + 0.5 * cv::arcLength(contour, true) + 1.0) / (f * f);
    cv::Rect box = cv::boundingRect(contour);
    piece.lo = {std::max(0, (box.x - 1) / f), std::max(0, (box.y - 1) / f)};
    piece.hi = {std::min(traced.width, (box.x - 1 + box.width + f - 1) / f),
                std::min(traced.height, (box.y - 1 + box.height + f - 1) / f)};
    if (piece.contour.size() < 3) {  // a speck: a piece all the same, but too small to outline
      piece.contour = {{piece.lo.x(), piece.lo.y()}, {piece.hi.x(), piece.lo.y()}, {piece.hi.x(), piece.hi.y()}};
    }
    traced.pieces.push_back(std::move(piece));
  }
  std::stable_sort(traced.pieces.begin(), traced.pieces.end(),
                   [](const ImagePiece& a, const ImagePiece& b) { return a.area > b.area; });
  return traced;
}

std::string describePieces(const TracedImage& traced) {
  std::string text = std::to_string(traced.pieces.size()) + " pieces:";
  size_t shown = std::min<size_t>(traced.pieces.size(), 4);
  for (size_t i = 0; i < shown; ++i) {
    const ImagePiece& p = traced.pieces[i];
    text += std::string(i ? "," : "") + " " + std::to_string(p.hi.x() - p.lo.x()) + " x " +
            std::to_string(p.hi.y() - p.lo.y()) + " px at (" + std::to_string(p.lo.x()) + ", " +
            std::to_string(p.lo.y()) + ")";
  }
  if (shown < traced.pieces.size()) text += ", ...";
  return text;
}

}  // namespace sp
