// Parts from images: the traced outline against the image's alpha, pieces, and the shipped
// puppets' carving (its share of the hide, the width of its motif lines).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "motion/triangulate.h"
#include "stages/parse/image_outline.h"
#include "stages/parse/puppet_parser.h"

namespace sp {
namespace {

std::string png(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", image, bytes);
  return std::string(bytes.begin(), bytes.end());
}

double polygonArea(const std::vector<Eigen::Vector2d>& p) { return std::abs(0.5 * signedDoubleArea(p)); }

// The area the hide covers with its holes filled: every pixel of alpha >= 0.5 plus every pixel
// that no path of lower alpha joins to the image's border. Counted, not traced.
double filledAlphaArea(const cv::Mat& rgba) {
  cv::Mat alpha;
  cv::extractChannel(rgba, alpha, 3);
  cv::Mat outside = alpha < 128;
  cv::copyMakeBorder(outside, outside, 1, 1, 1, 1, cv::BORDER_CONSTANT, 255);
  cv::floodFill(outside, cv::Point(0, 0), 128);  // the open screen around the part
  return static_cast<double>(outside.total()) - cv::countNonZero(outside == 128);
}

// A dyed ellipse with a notch, carved through with holes.
cv::Mat carvedEllipse() {
  cv::Mat image(240, 320, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cv::ellipse(image, {160, 120}, {130, 90}, 15, 0, 360, cv::Scalar(60, 90, 160, 210), cv::FILLED, cv::LINE_AA);
  std::vector<cv::Point> notch{{280, 100}, {200, 120}, {280, 150}};
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{notch}, cv::Scalar(0, 0, 0, 0), cv::LINE_AA);
  for (int x = 70; x < 200; x += 30) cv::circle(image, {x, 120}, 9, cv::Scalar(0, 0, 0, 0), cv::FILLED, cv::LINE_AA);
  return image;
}

TEST(ImageOutline, TracedAreaMatchesTheAlphaAreaWithinTwoPercent) {
  cv::Mat image = carvedEllipse();
  auto traced = traceImage(png(image), "image 'ellipse.png'");
  ASSERT_TRUE(traced.isOk()) << traced.status().message();
  ASSERT_EQ(traced->pieces.size(), 1u) << "holes do not split the hide";
  double alphaArea = filledAlphaArea(image), outline = polygonArea(traced->pieces[0].contour);
  EXPECT_NEAR(outline / alphaArea, 1.0, 0.02) << outline << " px^2 traced, " << alphaArea << " px^2 of hide";
  EXPECT_LT(traced->pieces[0].contour.size(), 200u) << "simplified, not every boundary pixel";
  EXPECT_GT(traced->pieces[0].contour.size(), 20u) << "the ellipse and its notch stay round";
}

TEST(ImageOutline, SimplifiedOutlineStaysWithinAPixelOfTheHidesEdge) {
  cv::Mat image = carvedEllipse();
  auto traced = traceImage(png(image), "image");
  ASSERT_TRUE(traced.isOk());
  std::vector<cv::Point2f> contour;
  for (auto& p : traced->pieces[0].contour) contour.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  // Every pixel whose alpha crosses 0.5 against its right neighbour sits on the edge; where
  // exactly, the alphas say (linear between the two centres).
  double worst = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x + 1 < image.cols; ++x) {
      double a = image.at<cv::Vec4b>(y, x)[3] / 255.0, b = image.at<cv::Vec4b>(y, x + 1)[3] / 255.0;
      if ((a >= 0.5) == (b >= 0.5)) continue;
      cv::Point2f edge(static_cast<float>(x + 0.5 + (0.5 - a) / (b - a)), static_cast<float>(y + 0.5));
      double inside = cv::pointPolygonTest(contour, edge, false);
      bool hole = cv::pointPolygonTest(contour, edge + cv::Point2f(3, 0), false) > 0 &&
                  cv::pointPolygonTest(contour, edge - cv::Point2f(3, 0), false) > 0 && inside > 0;
      if (hole) continue;  // a carved hole's edge, inside the outline
      worst = std::max(worst, std::abs(cv::pointPolygonTest(contour, edge, true)));
    }
  EXPECT_LE(worst, 1.1) << "px from the hide's edge to the simplified outline";
}

TEST(ImageOutline, SeparatePiecesAreCountedAndPlaced) {
  cv::Mat image(100, 200, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cv::rectangle(image, cv::Rect(10, 10, 60, 40), cv::Scalar(50, 50, 50, 255), cv::FILLED);
  cv::rectangle(image, cv::Rect(120, 50, 30, 30), cv::Scalar(50, 50, 50, 255), cv::FILLED);
  image.at<cv::Vec4b>(90, 190) = cv::Vec4b(0, 0, 0, 90);  // faint: below 0.5, no piece
  auto traced = traceImage(png(image), "image");
  ASSERT_TRUE(traced.isOk());
  ASSERT_EQ(traced->pieces.size(), 2u);
  EXPECT_EQ(describePieces(*traced), "2 pieces: 60 x 40 px at (10, 10), 30 x 30 px at (120, 50)");
  EXPECT_NEAR(polygonArea(traced->pieces[0].contour), 2400, 0.02 * 2400);
}

TEST(ImageOutline, ImageWithoutAlphaOrWithoutHide) {
  auto rgb = traceImage(png(cv::Mat(20, 20, CV_8UC3, cv::Scalar(1, 2, 3))), "image 'a.png'");
  ASSERT_FALSE(rgb.isOk());
  EXPECT_EQ(rgb.status().message().substr(0, 49), "image 'a.png' has no alpha channel (3 channels); ");
  auto clear = traceImage(png(cv::Mat(20, 20, CV_8UC4, cv::Scalar(9, 9, 9, 100))), "image");
  ASSERT_TRUE(clear.isOk());
  EXPECT_TRUE(clear->pieces.empty()) << "alpha below 0.5 everywhere: nothing to cut out";
  EXPECT_FALSE(traceImage("not a png", "image").isOk());
}

// The shipped puppets' parts: outline against alpha, and the carving the issue asks for.
class ShippedPuppet : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedPuppet, PartsAreImagesWhoseOutlinesMatchTheirAlpha) {
  RealFileSystem fs;
  ParseDeps deps;
  std::string file = "puppets/" + GetParam() + "/puppet.yaml";
  auto puppet = parsePuppetFile(fs, file, deps);
  ASSERT_TRUE(puppet.isOk()) << puppet.status().message();
  ASSERT_EQ(puppet->joints.size(), 10u);
  for (const Joint& joint : puppet->joints) {
    const Part& part = joint.part;
    ASSERT_TRUE(part.fromImage) << part.name;
    cv::Mat image = cv::imread(part.texture, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(image.channels(), 4) << part.texture;
    double ppm = image.cols / (part.imageMax.x() - part.imageMin.x());
    double outline = polygonArea(part.outline) * ppm * ppm, alpha = filledAlphaArea(image);
    EXPECT_NEAR(outline / alpha, 1.0, 0.02) << part.texture;
  }
}

// Carved-through share of a part's hide (its holes over its area with the holes filled).
double carvedShare(const cv::Mat& rgba) {
  cv::Mat alpha;
  cv::extractChannel(rgba, alpha, 3);
  double filled = filledAlphaArea(rgba);
  return (filled - cv::countNonZero(alpha >= 128)) / filled;
}

// Share of the hide in lines narrower than `width` px: what an opening with a disc that wide removes.
double thinShare(const cv::Mat& rgba, int width) {
  cv::Mat alpha;
  cv::extractChannel(rgba, alpha, 3);
  cv::Mat hide = alpha >= 128, opened;
  cv::morphologyEx(hide, opened, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {width, width}));
  return 1.0 - static_cast<double>(cv::countNonZero(opened)) / cv::countNonZero(hide);
}

TEST(ScholarCarving, RobeAndTorsoAreCarvedWithLinesTwoPixelsWideAt720p) {
  // The shipped screens are 3.2 m over 1280 px: 400 px/m. The scholar's images have 1200 px/m,
  // so 2 px at 720p are 6 image px.
  for (const char* part : {"skirt", "torso_head"}) {
    cv::Mat image = cv::imread(std::string("puppets/scholar/parts/") + part + ".png", cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(image.empty()) << part;
    EXPECT_GE(carvedShare(image), 0.15) << part;
    EXPECT_LT(thinShare(image, 6), 0.02) << part << ": hide in lines under 2 px at 720p";
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedPuppet, ::testing::Values("scholar", "lady", "general"));

}  // namespace
}  // namespace sp
