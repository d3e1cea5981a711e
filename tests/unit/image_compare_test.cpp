#include "cli/image_compare.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/file_system.h"

namespace sp {

namespace {
cv::Mat gradient() {
  cv::Mat m(120, 160, CV_8UC3);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<cv::Vec3b>(y, x) = cv::Vec3b(x, y, (x + y) / 2);
  return m;
}
}  // namespace

TEST(ImageCompare, IdenticalImagesAreWithin) {
  auto d = compareImages(gradient(), gradient(), {});
  ASSERT_TRUE(d.isOk());
  EXPECT_TRUE(std::isinf(d->psnr));
  EXPECT_EQ(d->ssim, 1);
  EXPECT_EQ(d->maxChannelDiff, 0);
  EXPECT_TRUE(d->within);
}

TEST(ImageCompare, ALittleNoiseIsWithinABlockIsNot) {
  cv::Mat noisy = gradient();
  noisy.at<cv::Vec3b>(10, 10)[0] += 2;
  auto small = compareImages(gradient(), noisy, {});
  ASSERT_TRUE(small.isOk());
  EXPECT_TRUE(small->within);
  EXPECT_EQ(small->maxChannelDiff, 2);

  cv::Mat blocked = gradient();
  cv::rectangle(blocked, {40, 40}, {80, 80}, cv::Scalar(255, 255, 255), -1);
  cv::Mat diff;
  auto big = compareImages(gradient(), blocked, {}, &diff);
  ASSERT_TRUE(big.isOk());
  EXPECT_FALSE(big->within);
  EXPECT_NEAR(big->shareOver, 41.0 * 41.0 / (120 * 160), 0.01);
  EXPECT_LT(big->ssim, 0.98);
  EXPECT_GT(diff.at<cv::Vec3b>(60, 60)[0], 200);
  EXPECT_EQ(diff.at<cv::Vec3b>(5, 5)[0], 0);
}

TEST(ImageCompare, SizeMismatchIsBadInput) {
  cv::Mat small(10, 10, CV_8UC3, cv::Scalar(0));
  auto d = compareImages(gradient(), small, {});
  EXPECT_EQ(d.status().code(), StatusCode::kBadInput);
  EXPECT_EQ(d.status().message(), "the images differ in size: 160x120 and 10x10");
}

TEST(ImageCompare, FoldersCompareFrameByFrame) {
  char tmpl[] = "/tmp/sp_cmp_XXXXXX";
  std::string dir = ::mkdtemp(tmpl);
  RealFileSystem fs;
  ASSERT_TRUE(fs.makeDirs(dir + "/a").isOk() && fs.makeDirs(dir + "/b").isOk());
  cv::imwrite(dir + "/a/00001.png", gradient());
  cv::imwrite(dir + "/b/00001.png", gradient());
  cv::Mat changed = gradient();
  cv::circle(changed, {80, 60}, 30, cv::Scalar(0, 0, 255), -1);
  cv::imwrite(dir + "/a/00002.png", gradient());
  cv::imwrite(dir + "/b/00002.png", changed);
  std::string worst;
  auto d = comparePaths(dir + "/a", dir + "/b", {}, dir + "/diff.png", &worst);
  ASSERT_TRUE(d.isOk()) << d.status().message();
  EXPECT_FALSE(d->within);
  EXPECT_EQ(worst, dir + "/a/00002.png");
  EXPECT_TRUE(fs.exists(dir + "/diff.png"));
  ASSERT_TRUE(fs.removeFile(dir + "/b/00002.png").isOk());
  auto missing = comparePaths(dir + "/a", dir + "/b", {}, "");
  EXPECT_EQ(missing.status().code(), StatusCode::kBadInput);
  EXPECT_EQ(missing.status().message(), dir + "/b/00002.png: error: frame missing (it is in " + dir + "/a)");
  (void)fs.removeTree(dir);
}

}  // namespace sp
