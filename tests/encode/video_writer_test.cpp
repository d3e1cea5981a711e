#include "stages/encode/video_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/file_system.h"

namespace sp {

namespace {

std::string run(const std::string& command) {
  std::array<char, 4096> buffer{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return out;
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

class VideoWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/sp_video_test_XXXXXX";
    dir = ::mkdtemp(tmpl);
    for (int i = 0; i < 30; ++i) {
      cv::Mat frame(180, 320, CV_8UC3, cv::Scalar(40, 90, 160));
      cv::circle(frame, {20 + i * 9, 90}, 25, cv::Scalar(20, 20, 20), -1);
      char name[64];
      std::snprintf(name, sizeof name, "/%05d.png", i + 1);
      frames.push_back(dir + name);
      cv::imwrite(frames.back(), frame);
    }
  }
  void TearDown() override {
    RealFileSystem fs;
    (void)fs.removeTree(dir);
  }
  std::string dir;
  std::vector<std::string> frames;
};

}  // namespace

TEST_F(VideoWriterTest, WritesH264Yuv420pWithEveryFrame) {
  auto result = encodeVideo(frames, dir + "/film.mp4", 25);
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ(result->codec, "h264");
  EXPECT_EQ(result->frames, 30);
  EXPECT_TRUE(result->warning.empty());
  std::string probe = run("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                          "stream=codec_name,profile,pix_fmt,width,height,nb_read_frames,r_frame_rate -show_entries "
                          "format=duration -of default=noprint_wrappers=1 " + dir + "/film.mp4");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=320"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=180"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=30"), std::string::npos) << probe;
  EXPECT_NE(probe.find("r_frame_rate=25/1"), std::string::npos) << probe;
  EXPECT_NE(probe.find("duration=1.2"), std::string::npos) << probe;
  // Nothing but the film is left in the folder (no temp files).
  RealFileSystem fs;
  for (auto& name : fs.listDir(dir)) EXPECT_EQ(name.find(kTempMarker), std::string::npos) << name;
}

TEST_F(VideoWriterTest, DownscaledPreview) {
  auto result = encodeVideo(frames, dir + "/preview.mp4", 25, 160);
  ASSERT_TRUE(result.isOk()) << result.status().message();
  std::string probe = run("ffprobe -v error -show_entries stream=codec_name,width,height -of "
                          "default=noprint_wrappers=1 " + dir + "/preview.mp4");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=160"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=90"), std::string::npos) << probe;
}

TEST_F(VideoWriterTest, MissingFrameIsAnErrorAndWritesNothing) {
  frames.push_back(dir + "/99999.png");
  auto result = encodeVideo(frames, dir + "/film.mp4", 25);
  EXPECT_FALSE(result.isOk());
  EXPECT_EQ(result.status().message(), "cannot read frame " + dir + "/99999.png");
  RealFileSystem fs;
  EXPECT_FALSE(fs.exists(dir + "/film.mp4"));
}

}  // namespace sp
