// pipeline/opencv_io: OpenCV's codecs through the module loaded on first use give what the
// cv:: functions give when called directly (this test links them directly too).
#include "pipeline/opencv_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

namespace sp {
namespace {

cv::Mat testImage() {
  cv::Mat image(37, 53, CV_8UC4);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.at<cv::Vec4b>(y, x) = cv::Vec4b(x * 4, y * 6, (x * y) % 251, 255 - x);
  return image;
}

TEST(OpenCvIo, EncodesAndDecodesAsOpenCvDoesDirectly) {
  cv::Mat image = testImage();
  std::vector<unsigned char> viaModule, direct;
  ASSERT_TRUE(opencv_io::imencode(".png", image, viaModule));
  ASSERT_TRUE(cv::imencode(".png", image, direct));
  EXPECT_EQ(viaModule, direct);
  cv::Mat decoded = opencv_io::imdecode(viaModule, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(decoded.type(), CV_8UC4);
  EXPECT_EQ(cv::norm(decoded, image, cv::NORM_INF), 0);
  cv::Mat colour = opencv_io::imdecode(viaModule, cv::IMREAD_COLOR);
  EXPECT_EQ(colour.type(), CV_8UC3);
}

TEST(OpenCvIo, BytesThatAreNoImageDecodeToNothing) {
  std::vector<unsigned char> junk{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
  EXPECT_TRUE(opencv_io::imdecode(junk, cv::IMREAD_UNCHANGED).empty());
}

TEST(OpenCvIo, WritesAFileOpenCvReadsBack) {
  const std::string path = (std::filesystem::temp_directory_path() / "sp-opencv-io-test.png").string();
  cv::Mat image = testImage();
  ASSERT_TRUE(opencv_io::imwrite(path, image));
  cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  std::remove(path.c_str());
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0);
}

TEST(OpenCvIo, WritesAVideoWhoseFramesAreCountedByDecoding) {
  const std::string path = (std::filesystem::temp_directory_path() / "sp-opencv-io-test.avi").string();
  auto writer = opencv_io::openVideoWriter(path, cv::CAP_FFMPEG, opencv_io::fourcc('M', 'J', 'P', 'G'), 25,
                                           cv::Size(64, 48), true);
  ASSERT_NE(writer, nullptr);
  cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(10, 120, 200));
  for (int i = 0; i < 7; ++i) writer->write(frame);
  writer->release();
  EXPECT_EQ(opencv_io::countFramesByDecoding(path, cv::CAP_FFMPEG), 7);
  std::remove(path.c_str());
  EXPECT_EQ(opencv_io::countFramesByDecoding(path, cv::CAP_FFMPEG), 0);
  EXPECT_EQ(opencv_io::fourcc('M', 'J', 'P', 'G'), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
}

}  // namespace
}  // namespace sp
