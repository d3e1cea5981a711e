#include "stages/encode/av_mux.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/file_system.h"
#include "stages/encode/video_writer.h"
#include "tests/encode/audio_compare.h"
#include "tests/test_support.h"

namespace sp {

namespace {

// 50 frames at 25 frames/s (2 s) of a moving disc, encoded once for every test.
class AvMuxTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = testing::makeTempDir();
    std::vector<std::string> frames;
    for (int i = 0; i < 50; ++i) {
      cv::Mat frame(180, 320, CV_8UC3, cv::Scalar(40, 90, 160));
      cv::circle(frame, {20 + i * 5, 90}, 25, cv::Scalar(20, 20, 20), -1);
      frames.push_back(dir + "/" + std::to_string(1000 + i) + ".png");
      cv::imwrite(frames.back(), frame);
    }
    EncodeSettings settings;
    auto videos = encodeVideos(frames, {{dir + "/video.mp4", 0}}, settings);
    ASSERT_TRUE(videos.isOk()) << videos.status().message();
  }
  static void TearDownTestSuite() {
    if (std::getenv("SP_KEEP_TEST_DIR")) return std::printf("kept %s\n", dir.c_str()), void();
    RealFileSystem fs;
    (void)fs.removeTree(dir);
  }

  // 2 s of 48 kHz stereo music: plucked notes of a changing melody (no two beats alike, so a
  // wrong alignment does not correlate) over a held chord. Tonal, as a soundtrack is; AAC
  // codes noise by its spectrum, not its waveform, so white noise would not correlate.
  static DecodedAudio music() {
    DecodedAudio a;
    a.rate = 48000;
    a.channels = 2;
    const double melody[] = {294, 330, 370, 440, 494, 440, 370, 330};
    for (int f = 0; f < 96000; ++f) {
      double t = f / 48000.0;
      int note = static_cast<int>(t / 0.25);
      double since = t - note * 0.25;
      double pluck = std::exp(-since * 9) * std::sin(6.2832 * melody[note % 8] * t);
      double chord = 0.12 * std::sin(6.2832 * 147 * t) + 0.08 * std::sin(6.2832 * 220 * t);
      a.samples.push_back(static_cast<float>(0.4 * pluck + chord));
      a.samples.push_back(static_cast<float>(0.3 * pluck + 0.8 * chord));
    }
    return a;
  }

  // The input for a mux of `video` (the suite's 2 s one unless named), with nothing beside it.
  static MuxInput twoSecondsOf(const std::string& video = dir + "/video.mp4") {
    MuxInput input;
    input.videoPath = video;
    input.seconds = 2.0;
    return input;
  }

  static std::string dir;
};
std::string AvMuxTest::dir;

}  // namespace

TEST(AacSampleSpan, EndsOneFrameShortForThePrimingFrameOnAWholeFrame) {
  // 2 s of mix: with its priming frame the track holds round(96000 / 1024) = 94 frames, so the
  // encoder is given 93 frames of it, from the start.
  auto [from, to] = aacSampleSpan(2.0, 96000);
  EXPECT_EQ(from, 0);
  EXPECT_EQ(to, 93 * 1024);
  auto [a, b] = aacSampleSpan(2.0, 500);  // less sound than asked: what there is (the encoder pads)
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, 500);
}

TEST_F(AvMuxTest, MuxesAacLc48kStereoOfTheVideosLengthThatPlaysTheMix) {
  DecodedAudio sound = music();
  MuxInput input = twoSecondsOf();
  input.audio = &sound;
  auto result = muxFilm(input, dir + "/film.mp4");
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ(result->audioCodec, "aac");
  std::string audio = testing::probeStream(dir + "/film.mp4", "audio");
  std::string video = testing::probeStream(dir + "/film.mp4", "video");
  EXPECT_EQ(testing::probeValue(audio, "codec_name"), "aac") << audio;
  EXPECT_EQ(testing::probeValue(audio, "profile"), "LC") << audio;
  EXPECT_EQ(testing::probeValue(audio, "sample_rate"), "48000") << audio;
  EXPECT_EQ(testing::probeValue(audio, "channels"), "2") << audio;
  EXPECT_EQ(testing::probeValue(video, "codec_name"), "h264") << video;
  double audioSeconds = std::stod(testing::probeValue(audio, "duration"));
  double videoSeconds = std::stod(testing::probeValue(video, "duration"));
  EXPECT_NEAR(audioSeconds, videoSeconds, 1.0 / 25) << audio << " / " << video;
  EXPECT_EQ(countFrames(dir + "/film.mp4"), 50);

  std::vector<float> decoded = testing::decodeWithFfmpeg(dir + "/film.mp4");
  ASSERT_FALSE(decoded.empty());
  int lag = 0;
  double r = testing::alignedCorrelation(sound.samples, decoded, 2048, &lag);
  std::printf("decoded %zu frames; correlation with the mix %.5f at a lag of %d samples\n", decoded.size() / 2, r, lag);
  EXPECT_GE(r, 0.99);
  EXPECT_NEAR(lag, kAacFrameSamples, 2) << "the sound plays one AAC priming frame (21.3 ms) behind the picture";
}

TEST_F(AvMuxTest, ASoundTrackEncodedAheadMuxesToTheSameSoundAsEncodingInTheMux) {
  DecodedAudio sound = music();
  auto encoded = encodeAacTrack(sound, 2.0, 160000, dir + "/sound.mp4");
  ASSERT_TRUE(encoded.isOk()) << encoded.status().message();
  EXPECT_EQ(*encoded, aacSampleSpan(2.0, sound.frames()).second);
  EXPECT_EQ(testing::probeStream(dir + "/sound.mp4", "video"), "");

  MuxInput ahead = twoSecondsOf();
  ahead.audioTrack = dir + "/sound.mp4";
  auto result = muxFilm(ahead, dir + "/ahead.mp4");
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ(result->audioCodec, "aac");
  EXPECT_EQ(countFrames(dir + "/ahead.mp4"), 50);
  std::string audio = testing::probeStream(dir + "/ahead.mp4", "audio");
  std::string video = testing::probeStream(dir + "/ahead.mp4", "video");
  EXPECT_NEAR(std::stod(testing::probeValue(audio, "duration")), std::stod(testing::probeValue(video, "duration")),
              1.0 / 25)
      << audio << " / " << video;

  MuxInput inMux = ahead;
  inMux.audioTrack.clear();
  inMux.audio = &sound;
  ASSERT_TRUE(muxFilm(inMux, dir + "/in-mux.mp4").isOk());
  std::vector<float> fromAhead = testing::decodeWithFfmpeg(dir + "/ahead.mp4");
  std::vector<float> fromMux = testing::decodeWithFfmpeg(dir + "/in-mux.mp4");
  ASSERT_FALSE(fromAhead.empty());
  EXPECT_TRUE(fromAhead == fromMux) << "the same AAC frames, copied rather than encoded in the mux";
}

// The track is encoded again over a second later (the resolution of an MP4's times), and the
// film comes out the same to the byte.
TEST_F(AvMuxTest, ASoundTrackEncodedAheadGivesTheSameFilmAnotherSecond) {
  DecodedAudio sound = music();
  std::vector<std::string> films;
  for (const char* name : {"first", "second"}) {
    if (!films.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    std::string track = dir + "/" + name + "-sound.mp4";
    ASSERT_TRUE(encodeAacTrack(sound, 2.0, 160000, track).isOk());
    MuxInput input = twoSecondsOf();
    input.audioTrack = track;
    films.push_back(dir + "/" + name + "-film.mp4");
    ASSERT_TRUE(muxFilm(input, films.back()).isOk());
    ASSERT_TRUE(clearMp4TimesInFile(films.back()).isOk());
  }
  std::string first = testing::readAll(films[0]), second = testing::readAll(films[1]);
  EXPECT_GT(first.size(), 1000u);
  EXPECT_TRUE(first == second);
}

TEST_F(AvMuxTest, ASoundTrackThatIsNotAnMp4FailsTheMux) {
  RealFileSystem fs;
  ASSERT_TRUE(fs.writeFileAtomic(dir + "/not-sound.mp4", "not a sound track").isOk());
  MuxInput input = twoSecondsOf();
  input.audioTrack = dir + "/not-sound.mp4";
  EXPECT_FALSE(muxFilm(input, dir + "/bad-sound.mp4").isOk());
}

TEST_F(AvMuxTest, AddsTheCaptionsAsAMovTextTrack) {
  MuxInput input = twoSecondsOf();
  input.captions = {{0.2, 0.9, "书生过桥"}, {1.2, 1.8, "second & last"}};
  auto result = muxFilm(input, dir + "/captioned.mp4");
  ASSERT_TRUE(result.isOk()) << result.status().message();
  EXPECT_EQ(result->subtitleCodec, "mov_text");
  std::string subtitle = testing::probeStream(dir + "/captioned.mp4", "subtitle");
  EXPECT_EQ(testing::probeValue(subtitle, "codec_name"), "mov_text") << subtitle;
  EXPECT_EQ(testing::probeStream(dir + "/captioned.mp4", "audio"), "");
  // FFmpeg reads the cues back with their times.
  std::string cues = testing::commandOutput("ffmpeg -v error -i '" + dir + "/captioned.mp4' -map 0:s:0 -f webvtt - 2>&1");
  EXPECT_NE(cues.find("00:00.200 --> 00:00.900\n书生过桥"), std::string::npos) << cues;
  EXPECT_NE(cues.find("00:01.200 --> 00:01.800\nsecond & last"), std::string::npos) << cues;
}

TEST_F(AvMuxTest, TheSameInputsGiveTheSameBytes) {
  DecodedAudio sound = music();
  MuxInput input = twoSecondsOf();
  input.audio = &sound;
  input.captions = {{0.5, 1.5, "一"}};
  for (const char* name : {"/one.mp4", "/two.mp4"}) {
    ASSERT_TRUE(muxFilm(input, dir + name).isOk());
    ASSERT_TRUE(clearMp4TimesInFile(dir + name).isOk());
  }
  std::string one = testing::readAll(dir + "/one.mp4"), two = testing::readAll(dir + "/two.mp4");
  EXPECT_GT(one.size(), 1000u);
  EXPECT_TRUE(one == two);
}

TEST_F(AvMuxTest, FailsWhenTheVideoIsNotAnMp4) {
  RealFileSystem fs;
  ASSERT_TRUE(fs.writeFileAtomic(dir + "/not.mp4", "not a video").isOk());
  MuxInput input = twoSecondsOf(dir + "/not.mp4");
  input.captions = {{0.5, 1.5, "x"}};
  auto result = muxFilm(input, dir + "/bad.mp4");
  EXPECT_FALSE(result.isOk());
}

namespace {

// A fresh folder `name` in the suite's folder, holding the encoded video under each of `names`
// (the video-only files that muxInto takes).
std::string folderWithVideo(const std::string& dir, const std::string& name, const std::vector<std::string>& names) {
  RealFileSystem fs;
  const std::string sub = dir + "/" + name;
  EXPECT_TRUE(fs.makeDirs(sub).isOk());
  auto video = fs.readFile(dir + "/video.mp4");
  EXPECT_TRUE(video.isOk());
  for (const std::string& n : names) EXPECT_TRUE(fs.writeFileAtomic(sub + "/" + n, video.isOk() ? *video : "").isOk());
  return sub;
}

// A caption track and no sound, for the 2 s video.
MuxInput captionsOnly() {
  MuxInput input;
  input.seconds = 2.0;
  input.captions = {{0.5, 1.5, "x"}};
  return input;
}

// The names in a folder.
std::vector<std::string> namesIn(const std::string& folder) {
  std::vector<std::string> names;
  for (auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  return names;
}

}  // namespace

// A Ctrl-C while the film and the preview are being muxed (side by side): both muxes stop,
// neither target lands, every video-only and temp file is gone, and the stop is reported as an
// interruption.
TEST_F(AvMuxTest, AnInterruptedMuxLeavesNoVideoOnlyOrTempFile) {
  const std::string sub = folderWithVideo(dir, "interrupted", {"film.mp4.tmp.video.mp4", "preview.mp4.tmp.video.mp4"});
  std::atomic<int> asked{0};
  auto stopWhileMuxing = [&] { return ++asked > 0; };
  auto result = muxInto(captionsOnly(),
                        {{sub + "/film.mp4.tmp.video.mp4", sub + "/film.mp4"},
                         {sub + "/preview.mp4.tmp.video.mp4", sub + "/preview.mp4"}},
                        50, stopWhileMuxing);
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(result.status().code(), StatusCode::kInterrupted) << result.status().message();
  EXPECT_GE(asked.load(), 2);  // both muxes were asked
  EXPECT_EQ(namesIn(sub), std::vector<std::string>{});
}

TEST_F(AvMuxTest, WhenOneTargetFailsNoTargetLands) {
  const std::string sub = folderWithVideo(dir, "one-fails", {"film.mp4.tmp.video.mp4"});
  RealFileSystem fs;
  ASSERT_TRUE(fs.writeFileAtomic(sub + "/preview.mp4.tmp.video.mp4", "not an mp4").isOk());
  auto result = muxInto(captionsOnly(),
                        {{sub + "/film.mp4.tmp.video.mp4", sub + "/film.mp4"},
                         {sub + "/preview.mp4.tmp.video.mp4", sub + "/preview.mp4"}},
                        50);
  ASSERT_FALSE(result.isOk());
  EXPECT_EQ(namesIn(sub), std::vector<std::string>{}) << "the film must not land without its preview";
}

TEST_F(AvMuxTest, MuxingTwoTargetsAtOnceGivesTheBytesOfMuxingEachAlone) {
  const std::string sub =
      folderWithVideo(dir, "side-by-side", {"a.mp4.tmp.video.mp4", "b.mp4.tmp.video.mp4", "alone.mp4.tmp.video.mp4"});
  ASSERT_TRUE(muxInto(captionsOnly(),
                      {{sub + "/a.mp4.tmp.video.mp4", sub + "/a.mp4"}, {sub + "/b.mp4.tmp.video.mp4", sub + "/b.mp4"}}, 50)
                  .isOk());
  ASSERT_TRUE(muxInto(captionsOnly(), {{sub + "/alone.mp4.tmp.video.mp4", sub + "/alone.mp4"}}, 50).isOk());
  RealFileSystem fs;
  auto a = fs.readFile(sub + "/a.mp4"), b = fs.readFile(sub + "/b.mp4"), alone = fs.readFile(sub + "/alone.mp4");
  ASSERT_TRUE(a.isOk() && b.isOk() && alone.isOk());
  EXPECT_EQ(*a, *alone);
  EXPECT_EQ(*b, *alone);
}

}  // namespace sp
