#include "pipeline/image_header.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "pipeline/file_system.h"

namespace sp {
namespace {

std::string encoded(const std::string& extension, int width, int height) {
  std::vector<unsigned char> bytes;
  cv::imencode(extension, cv::Mat(height, width, CV_8UC3, cv::Scalar(10, 20, 30)), bytes);
  return std::string(bytes.begin(), bytes.end());
}

TEST(ImageHeader, ReadsAPngsAndAJpegsSizeFromTheHeader) {
  std::uint64_t w = 0, h = 0;
  ASSERT_TRUE(pngSize(encoded(".png", 37, 21), w, h));
  EXPECT_EQ(w, 37u);
  EXPECT_EQ(h, 21u);
  ASSERT_TRUE(jpegSize(encoded(".jpg", 45, 19), w, h));
  EXPECT_EQ(w, 45u);
  EXPECT_EQ(h, 19u);
  EXPECT_FALSE(jpegSize(encoded(".png", 4, 4), w, h));
  EXPECT_FALSE(jpegSize("\xFF\xD8\xFF garbage", w, h));  // a JPEG signature and nothing readable
}

TEST(ImageHeader, AcceptsSmallPngAndJpegAndRefusesOtherFormats) {
  EXPECT_TRUE(checkImagePixels(encoded(".png", 8, 8), "image").isOk());
  EXPECT_TRUE(checkImagePixels(encoded(".jpg", 8, 8), "image").isOk());
  Status bmp = checkImagePixels(encoded(".bmp", 8, 8), "texture file 'a.bmp'");
  EXPECT_EQ(bmp.code(), StatusCode::kBadInput);
  EXPECT_NE(bmp.message().find("texture file 'a.bmp' is not a PNG or JPEG image"), std::string::npos) << bmp.message();
}

TEST(ImageHeader, RefusesAJpegBombByItsHeader) {
  RealFileSystem fs;
  auto bomb = fs.readFile(std::string(SHADOWPLAY_SOURCE_DIR) + "/tests/bad-input/assets/bomb-30000x30000.jpg");
  ASSERT_TRUE(bomb.isOk());
  std::uint64_t w = 0, h = 0;
  ASSERT_TRUE(jpegSize(*bomb, w, h));
  EXPECT_EQ(w * h, 900'000'000u);
  Status s = checkImagePixels(*bomb, "image");
  EXPECT_NE(s.message().find("is 30000 x 30000 pixels; the limit is 67 million pixels"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace sp
