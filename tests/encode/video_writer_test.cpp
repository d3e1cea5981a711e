#include "stages/encode/video_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "pipeline/file_system.h"
#include "pipeline/written_frames.h"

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

// The probe of a file: codec, profile, pixel format, size, frames counted by decoding, rate, duration.
std::string probe(const std::string& path) {
  return run("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
             "stream=codec_name,profile,pix_fmt,width,height,nb_read_frames,r_frame_rate -show_entries "
             "format=duration -of default=noprint_wrappers=1 " + path);
}

std::string readBytes(const std::string& path) {
  RealFileSystem fs;
  auto bytes = fs.readFile(path);
  return bytes.isOk() ? *bytes : std::string();
}

void expectNoTempFiles(const std::string& dir) {
  RealFileSystem fs;
  for (auto& name : fs.listDir(dir)) EXPECT_EQ(name.find(kTempMarker), std::string::npos) << name;
}

TEST_F(VideoWriterTest, WritesH264HighYuv420pWithEveryFrameAtTheScenesQuality) {
  EncodeSettings settings;
  auto result = encodeVideos(frames, {{dir + "/film.mp4", 0}}, settings);
  ASSERT_TRUE(result.isOk()) << result.status().message();
  ASSERT_EQ(result->size(), 1u);
  const EncodeResult& film = result->front();
  EXPECT_EQ(film.codec, "h264");
  EXPECT_EQ(film.encoder, "x264enc (GStreamer)");
  EXPECT_EQ(film.crf, crfForQuality(90));
  EXPECT_EQ(film.frames, 30);
  EXPECT_TRUE(film.warning.empty()) << film.warning;
  std::string p = probe(dir + "/film.mp4");
  EXPECT_NE(p.find("codec_name=h264"), std::string::npos) << p;
  EXPECT_NE(p.find("profile=High"), std::string::npos) << p;
  EXPECT_NE(p.find("pix_fmt=yuv420p"), std::string::npos) << p;
  EXPECT_NE(p.find("width=320"), std::string::npos) << p;
  EXPECT_NE(p.find("height=180"), std::string::npos) << p;
  EXPECT_NE(p.find("nb_read_frames=30"), std::string::npos) << p;
  EXPECT_NE(p.find("r_frame_rate=25/1"), std::string::npos) << p;
  EXPECT_NE(p.find("duration=1.2"), std::string::npos) << p;
  expectNoTempFiles(dir);
}

TEST_F(VideoWriterTest, FilmAndDownscaledPreviewInOnePass) {
  int calls = 0;
  auto result = encodeVideos(frames, {{dir + "/film.mp4", 0}, {dir + "/preview.mp4", 160, 60}}, EncodeSettings{},
                             [&](int done) { EXPECT_EQ(done, ++calls); });
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ(calls, 30);
  ASSERT_EQ(result->size(), 2u);
  EXPECT_EQ((*result)[1].width, 160);
  EXPECT_EQ((*result)[1].height, 90);
  EXPECT_EQ((*result)[0].crf, crfForQuality(90));  // the settings' quality
  EXPECT_EQ((*result)[1].crf, crfForQuality(60));  // the preview's own
  std::string p = probe(dir + "/preview.mp4");
  EXPECT_NE(p.find("codec_name=h264"), std::string::npos) << p;
  EXPECT_NE(p.find("width=160"), std::string::npos) << p;
  EXPECT_NE(p.find("height=90"), std::string::npos) << p;
  EXPECT_NE(p.find("nb_read_frames=30"), std::string::npos) << p;
}

TEST_F(VideoWriterTest, HigherQualityWritesMoreBytes) {
  EncodeSettings coarse, fine;
  coarse.quality = 20;
  fine.quality = 100;
  auto a = encodeVideos(frames, {{dir + "/coarse.mp4", 0}}, coarse);
  auto b = encodeVideos(frames, {{dir + "/fine.mp4", 0}}, fine);
  ASSERT_TRUE(a.isOk() && b.isOk());
  EXPECT_EQ(a->front().crf, crfForQuality(20));
  EXPECT_EQ(b->front().crf, 10);
  size_t coarseBytes = readBytes(dir + "/coarse.mp4").size();
  size_t fineBytes = readBytes(dir + "/fine.mp4").size();
  EXPECT_GT(fineBytes, coarseBytes * 3 / 2) << coarseBytes << " vs " << fineBytes;
}

// x264enc's `pass=qual` caps the rate at 2 Mbit/s (its `bitrate` property) unless the VBV is
// switched off: one second of noise at crf 10 then fit in about 410 KB (2,048 kbit plus the
// 1,228 kbit buffer). Uncapped, the crf holds and the same second takes well over twice that.
TEST_F(VideoWriterTest, TheRateFactorIsNotCappedByAVbvLimit) {
  std::vector<std::string> noisy;
  cv::RNG rng(18);
  for (int i = 0; i < 25; ++i) {
    cv::Mat frame(180, 320, CV_8UC3);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    char name[64];
    std::snprintf(name, sizeof name, "/noise%05d.png", i + 1);
    noisy.push_back(dir + name);
    cv::imwrite(noisy.back(), frame);
  }
  EncodeSettings fine;
  fine.quality = 100;
  auto result = encodeVideos(noisy, {{dir + "/noise.mp4", 0}}, fine);
  ASSERT_TRUE(result.isOk()) << result.status().message();
  size_t bytes = readBytes(dir + "/noise.mp4").size();
  EXPECT_GT(bytes, 1000u * 1000u) << bytes << " bytes for 1 s at crf 10: a rate cap is still on";
}

// Each target is encoded at its own x264 preset: ultrafast (no CABAC, no deblocking) writes the
// same frames at the same crf in clearly more bytes than slower, and the result says which ran.
TEST_F(VideoWriterTest, EachTargetIsEncodedAtItsOwnPreset) {
  auto result = encodeVideos(frames, {{dir + "/quick.mp4", 0, 0, "ultrafast"}, {dir + "/small.mp4", 0, 0, "slower"}},
                             EncodeSettings{});
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ((*result)[0].preset, "ultrafast");
  EXPECT_EQ((*result)[1].preset, "slower");
  EXPECT_EQ((*result)[0].crf, (*result)[1].crf);
  size_t quick = readBytes(dir + "/quick.mp4").size(), small = readBytes(dir + "/small.mp4").size();
  EXPECT_GT(quick, small * 5 / 4) << quick << " vs " << small;
}

TEST_F(VideoWriterTest, AnUnknownPresetIsAnErrorAndWritesNothing) {
  auto result = encodeVideos(frames, {{dir + "/film.mp4", 0}, {dir + "/preview.mp4", 160, 60, "speedy"}}, EncodeSettings{});
  ASSERT_FALSE(result.isOk());
  EXPECT_NE(result.status().message().find("'speedy' is not one of x264's speed presets"), std::string::npos)
      << result.status().message();
  RealFileSystem fs;
  EXPECT_FALSE(fs.exists(dir + "/film.mp4"));
  EXPECT_FALSE(fs.exists(dir + "/preview.mp4"));
  expectNoTempFiles(dir);
}

TEST_F(VideoWriterTest, TwoEncodesOfTheSameFramesAreByteIdentical) {
  ASSERT_TRUE(encodeVideos(frames, {{dir + "/a.mp4", 0}, {dir + "/pa.mp4", 160}}, EncodeSettings{}).isOk());
  // The muxer stamps the time in seconds; make sure the clock has moved on.
  ::usleep(1100 * 1000);
  ASSERT_TRUE(encodeVideos(frames, {{dir + "/b.mp4", 0}, {dir + "/pb.mp4", 160}}, EncodeSettings{}).isOk());
  std::string a = readBytes(dir + "/a.mp4");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == readBytes(dir + "/b.mp4"));
  EXPECT_TRUE(readBytes(dir + "/pa.mp4") == readBytes(dir + "/pb.mp4"));
}

// The pixels a frame file decodes to, as the render stage keeps them (WrittenFrames).
FramePixels pixelsOfFile(const std::string& path) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR), rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  FramePixels p;
  p.width = rgb.cols;
  p.height = rgb.rows;
  p.rgb.assign(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
  return p;
}

TEST_F(VideoWriterTest, FramesKeptInMemoryGiveTheSameFilmAsTheFilesDecoded) {
  ASSERT_TRUE(encodeVideos(frames, {{dir + "/decoded.mp4", 0}, {dir + "/pdecoded.mp4", 160}}, EncodeSettings{}).isOk());
  RealFileSystem fs;
  WrittenFrames written;
  for (const std::string& f : frames) ASSERT_TRUE(written.add(f, *fs.statFile(f), pixelsOfFile(f)));
  EncodeSettings settings;
  settings.writtenFrames = &written;
  ASSERT_TRUE(encodeVideos(frames, {{dir + "/kept.mp4", 0}, {dir + "/pkept.mp4", 160}}, settings).isOk());
  EXPECT_EQ(written.taken(), frames.size()) << "every frame came from memory";
  EXPECT_EQ(written.bytesHeld(), 0u);
  std::string decoded = readBytes(dir + "/decoded.mp4");
  ASSERT_FALSE(decoded.empty());
  EXPECT_TRUE(decoded == readBytes(dir + "/kept.mp4"));
  EXPECT_TRUE(readBytes(dir + "/pdecoded.mp4") == readBytes(dir + "/pkept.mp4"));
}

TEST_F(VideoWriterTest, KeptPixelsAreUsedOnlyWhileTheFileIsAsWritten) {
  // Held pixels that differ from the files show which way each frame came: black where taken.
  RealFileSystem fs;
  auto keepBlack = [&](WrittenFrames& written) {
    for (const std::string& f : frames) {
      FramePixels black = pixelsOfFile(f);
      std::fill(black.rgb.begin(), black.rgb.end(), 0);
      ASSERT_TRUE(written.add(f, *fs.statFile(f), std::move(black)));
    }
  };
  auto firstFrameMean = [&](const std::string& film) {
    cv::VideoCapture in(film, cv::CAP_FFMPEG);
    cv::Mat frame;
    EXPECT_TRUE(in.read(frame)) << film;
    return frame.empty() ? -1.0 : cv::mean(frame)[0];
  };
  EncodeSettings settings;
  WrittenFrames asWritten;
  keepBlack(asWritten);
  settings.writtenFrames = &asWritten;
  ASSERT_TRUE(encodeVideos(frames, {{dir + "/taken.mp4", 0}}, settings).isOk());
  EXPECT_LT(firstFrameMean(dir + "/taken.mp4"), 2.0);

  WrittenFrames stale;
  keepBlack(stale);
  for (const std::string& f : frames) {  // each file rewritten since: another inode and mtime
    auto bytes = fs.readFile(f);
    ASSERT_TRUE(bytes.isOk());
    ASSERT_TRUE(fs.writeFileAtomic(f, *bytes).isOk());
  }
  settings.writtenFrames = &stale;
  ASSERT_TRUE(encodeVideos(frames, {{dir + "/decoded.mp4", 0}}, settings).isOk());
  EXPECT_EQ(stale.taken(), 0u);
  EXPECT_GT(firstFrameMean(dir + "/decoded.mp4"), 30.0) << "the files' blue background";
}

TEST_F(VideoWriterTest, FfmpegFallbackWarnsThatQualityWasNotApplied) {
  EncodeSettings settings;
  settings.backends = {VideoBackend::kFfmpegH264};
  auto result = encodeVideos(frames, {{dir + "/film.mp4", 0}}, settings);
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ(result->front().codec, "h264");
  EXPECT_EQ(result->front().crf, -1);
  EXPECT_NE(result->front().warning.find("video.quality was not applied"), std::string::npos);
  EXPECT_NE(probe(dir + "/film.mp4").find("nb_read_frames=30"), std::string::npos);
}

TEST_F(VideoWriterTest, Mpeg4FallbackWarnsAndWritesMpeg4) {
  EncodeSettings settings;
  settings.backends = {VideoBackend::kFfmpegMpeg4};
  auto result = encodeVideos(frames, {{dir + "/film.mp4", 0}}, settings);
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ(result->front().codec, "mpeg4");
  EXPECT_NE(result->front().warning.find("MPEG-4 Part 2"), std::string::npos);
  std::string p = probe(dir + "/film.mp4");
  EXPECT_NE(p.find("codec_name=mpeg4"), std::string::npos) << p;
  EXPECT_NE(p.find("nb_read_frames=30"), std::string::npos) << p;
}

TEST_F(VideoWriterTest, NoEncoderIsAnErrorAndWritesNothing) {
  EncodeSettings settings;
  settings.backends = {};
  auto result = encodeVideos(frames, {{dir + "/film.mp4", 0}}, settings);
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.status().message(), "no video encoder could be opened for " + dir + "/film.mp4");
  RealFileSystem fs;
  EXPECT_FALSE(fs.exists(dir + "/film.mp4"));
  expectNoTempFiles(dir);
}

TEST_F(VideoWriterTest, MissingFrameIsAnErrorAndWritesNoTarget) {
  frames.push_back(dir + "/99999.png");
  auto result = encodeVideos(frames, {{dir + "/film.mp4", 0}, {dir + "/preview.mp4", 160}}, EncodeSettings{});
  EXPECT_FALSE(result.isOk());
  EXPECT_EQ(result.status().message(), "cannot read frame " + dir + "/99999.png");
  RealFileSystem fs;
  EXPECT_FALSE(fs.exists(dir + "/film.mp4"));
  EXPECT_FALSE(fs.exists(dir + "/preview.mp4"));
  expectNoTempFiles(dir);
}

TEST_F(VideoWriterTest, StopEndsTheEncodeAsInterruptedAndLeavesNothing) {
  int seen = 0;
  auto result = encodeVideos(
      frames, {{dir + "/film.mp4", 0}}, EncodeSettings{}, [&](int done) { seen = done; }, [&] { return seen >= 5; });
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.status().code(), StatusCode::kInterrupted);
  EXPECT_EQ(seen, 5);
  RealFileSystem fs;
  EXPECT_FALSE(fs.exists(dir + "/film.mp4"));
  expectNoTempFiles(dir);
}

namespace {

// A 1280x720 picture with smooth shading, hard edges and thin lines, like a rendered frame.
cv::Mat testPicture() {
  cv::Mat picture(720, 1280, CV_8UC3);
  for (int y = 0; y < picture.rows; ++y)
    for (int x = 0; x < picture.cols; ++x)
      picture.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x / 5), static_cast<uchar>(y / 3), 90);
  cv::circle(picture, {640, 360}, 200, {20, 40, 200}, cv::FILLED);
  for (int x = 100; x < 1200; x += 37) cv::line(picture, {x, 0}, {x + 80, 719}, {250, 250, 250}, 1);
  cv::rectangle(picture, {900, 100}, {1100, 300}, {0, 0, 0}, cv::FILLED);
  return picture;
}

}  // namespace

TEST(ShrinkFrame, StaysCloseToAnAreaAverage) {
  const cv::Mat picture = testPicture();
  cv::Mat shrunk, area;
  shrinkFrame(picture, 480, 270, shrunk);
  cv::resize(picture, area, cv::Size(480, 270), 0, 0, cv::INTER_AREA);
  ASSERT_EQ(shrunk.size(), cv::Size(480, 270));
  ASSERT_EQ(shrunk.type(), CV_8UC3);
  cv::Mat difference;
  cv::absdiff(shrunk, area, difference);
  const cv::Scalar mean = cv::mean(difference);
  for (int c = 0; c < 3; ++c) EXPECT_LT(mean[c], 2.0) << "channel " << c;
}

TEST(ShrinkFrame, AFinePatternBecomesItsAverageInsteadOfAliasing) {
  cv::Mat checkers(720, 1280, CV_8UC3);
  for (int y = 0; y < checkers.rows; ++y)
    for (int x = 0; x < checkers.cols; ++x) checkers.at<cv::Vec3b>(y, x) = cv::Vec3b::all((x + y) % 2 ? 255 : 0);
  cv::Mat shrunk;
  shrinkFrame(checkers, 480, 270, shrunk);
  cv::Scalar mean, deviation;
  cv::meanStdDev(shrunk, mean, deviation);
  EXPECT_NEAR(mean[0], 127.5, 2.0);
  EXPECT_LT(deviation[0], 2.0);  // a plain bilinear shrink gives bands of black and white here
}

TEST(ShrinkFrame, AHalfSizeTargetIsTheExactTwoByTwoMeans) {
  const cv::Mat picture = testPicture();
  cv::Mat shrunk, area;
  shrinkFrame(picture, 640, 360, shrunk);
  cv::resize(picture, area, cv::Size(640, 360), 0, 0, cv::INTER_AREA);
  EXPECT_EQ(cv::norm(shrunk, area, cv::NORM_INF), 0.0);
}

TEST(CrfForQuality, MapsTheScenesQualityOntoX264sRateFactor) {
  EXPECT_EQ(crfForQuality(100), 10);
  EXPECT_EQ(crfForQuality(90), 14);
  EXPECT_EQ(crfForQuality(50), 30);
  EXPECT_EQ(crfForQuality(1), 50);
  for (int q = 2; q <= 100; ++q) EXPECT_LE(crfForQuality(q), crfForQuality(q - 1)) << q;
}

}  // namespace sp
