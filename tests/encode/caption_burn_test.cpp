#include "stages/encode/caption_burn.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace sp {

namespace {

// The bounding box of the pixels that differ between two frames.
cv::Rect changed(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::Mat gray;
  cv::cvtColor(diff, gray, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point> points;
  cv::findNonZero(gray > 8, points);
  return points.empty() ? cv::Rect() : cv::boundingRect(points);
}

}  // namespace

TEST(CaptionBurn, DrawsAChineseLineCentredLowOnTheScreenWhileItShows) {
  auto burner = CaptionBurner::make({{1.0, 2.0, "书生过桥"}}, 640, 360);
  ASSERT_TRUE(burner.isOk()) << burner.status().message();
  cv::Mat blank(360, 640, CV_8UC3, cv::Scalar(60, 120, 180));
  cv::Mat before = blank.clone(), during = blank.clone(), after = blank.clone();
  (*burner)->draw(0.96, before);
  (*burner)->draw(1.0, during);
  (*burner)->draw(2.0, after);
  EXPECT_EQ(cv::norm(before, blank), 0);
  EXPECT_EQ(cv::norm(after, blank), 0);
  cv::Rect ink = changed(during, blank);
  ASSERT_GT(ink.area(), 0);
  EXPECT_NEAR(ink.x + ink.width / 2.0, 320, 8) << "centred";
  EXPECT_GT(ink.y, 360 * 0.7) << "low on the screen";
  EXPECT_LE(ink.y + ink.height, 360);
  // Four CJK glyphs at about 0.06 of the height each: wider than three, narrower than six.
  EXPECT_GT(ink.width, 3 * 360 * 0.06);
  EXPECT_LT(ink.width, 6 * 360 * 0.06 + 20);
}

TEST(CaptionBurn, GivesTheSamePixelsEveryTime) {
  auto a = CaptionBurner::make({{0, 1, "小桥流水"}}, 320, 180);
  auto b = CaptionBurner::make({{0, 1, "小桥流水"}}, 320, 180);
  ASSERT_TRUE(a.isOk() && b.isOk());
  EXPECT_EQ(cv::norm((*a)->image(0), (*b)->image(0)), 0);
}

}  // namespace sp
