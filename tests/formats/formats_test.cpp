// The stage file formats read back what they wrote, and refuse what is not theirs.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "formats/frame_png.h"
#include "formats/frames_file.h"
#include "formats/motion_file.h"
#include "formats/phase_file.h"
#include "formats/trajectory_file.h"

namespace sp {
namespace {

// A noisy image with flat runs, like a frame of cloth weave with a shadow on it.
cv::Mat testPicture(int width, int height) {
  cv::Mat rgb(height, width, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(rgb, cv::RNG::UNIFORM, 0, 256);
  if (width > 4 && height > 4) rgb(cv::Rect(width / 4, height / 4, width / 2, height / 2)).setTo(cv::Scalar(20, 30, 40));
  return rgb;
}

// What libpng (through OpenCV) decodes, in RGB.
cv::Mat decodedRgb(const std::string& png) {
  cv::Mat bgr = cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_UNCHANGED);
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

TEST(FramePng, DecodesToTheSamePixelsAtEveryLevelAndSize) {
  for (cv::Size size : {cv::Size(1, 1), cv::Size(7, 3), cv::Size(320, 180)})
    for (int level : {0, 1, 6, 9}) {
      cv::Mat rgb = testPicture(size.width, size.height);
      FramePngWriter writer(level);
      auto png = writer.encode({rgb.data, rgb.cols, rgb.rows, static_cast<std::ptrdiff_t>(rgb.step[0])});
      ASSERT_TRUE(png.isOk()) << png.status().message();
      cv::Mat back = decodedRgb(*png);
      ASSERT_EQ(back.type(), CV_8UC3) << size << " level " << level;
      ASSERT_EQ(back.size(), rgb.size());
      EXPECT_EQ(cv::norm(back, rgb, cv::NORM_INF), 0.0) << size << " level " << level;
    }
}

// decodeFrameBgr reads the render stage's PNGs itself and any other image through OpenCV, to
// the same pixels as OpenCV; bytes that are no image give an empty image.
TEST(FramePng, DecodeFrameBgrReadsFramesAndOtherImagesAsOpenCvDoes) {
  FramePngReader reader;
  cv::Mat rgb = testPicture(64, 36);
  auto png = FramePngWriter(1).encode({rgb.data, rgb.cols, rgb.rows, static_cast<std::ptrdiff_t>(rgb.step[0])});
  ASSERT_TRUE(png.isOk());
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::Mat frame = decodeFrameBgr(*png, reader);
  ASSERT_EQ(frame.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(frame, bgr, cv::NORM_INF), 0.0);

  cv::Mat withAlpha(20, 30, CV_8UC4, cv::Scalar(10, 20, 30, 128));  // not a frame PNG: RGBA
  std::vector<uchar> other;
  ASSERT_TRUE(cv::imencode(".png", withAlpha, other));
  cv::Mat read = decodeFrameBgr(std::string(other.begin(), other.end()), reader);
  ASSERT_EQ(read.type(), CV_8UC3);
  EXPECT_EQ(read.size(), cv::Size(30, 20));
  EXPECT_EQ(read.at<cv::Vec3b>(5, 5), cv::Vec3b(10, 20, 30));

  EXPECT_TRUE(decodeFrameBgr("not an image", reader).empty());
}

TEST(FramePng, BgrFromPixelsGivesWhatDecodingTheirPngGives) {
  FramePngReader reader;
  cv::Mat rgb = testPicture(64, 36);  // odd colours in every channel: a swapped pair shows
  auto png = FramePngWriter(1).encode({rgb.data, rgb.cols, rgb.rows, static_cast<std::ptrdiff_t>(rgb.step[0])});
  ASSERT_TRUE(png.isOk());
  FramePixels pixels;
  pixels.width = rgb.cols;
  pixels.height = rgb.rows;
  pixels.rgb.assign(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
  cv::Mat kept = bgrFromPixels(pixels), decoded = decodeFrameBgr(*png, reader);
  ASSERT_EQ(kept.type(), CV_8UC3);
  ASSERT_EQ(kept.size(), decoded.size());
  EXPECT_EQ(cv::norm(kept, decoded, cv::NORM_INF), 0.0);

  pixels.rgb.pop_back();  // not width x height x 3 bytes
  EXPECT_TRUE(bgrFromPixels(pixels).empty());
  EXPECT_TRUE(bgrFromPixels(FramePixels{}).empty());
}

// Level 1 is igzip's: a frame-sized picture gives the same bytes from any writer, every time,
// and libpng reads them as the picture.
TEST(FramePng, LevelOneGivesTheSameBytesFromEveryWriter) {
  cv::Mat rgb = testPicture(1280, 720);
  const RgbRows rows{rgb.data, rgb.cols, rgb.rows, static_cast<std::ptrdiff_t>(rgb.step[0])};
  FramePngWriter first(1), second(1);
  auto a = first.encode(rows), b = second.encode(rows), again = first.encode(rows);
  ASSERT_TRUE(a.isOk() && b.isOk() && again.isOk());
  EXPECT_TRUE(*a == *b);
  EXPECT_TRUE(*a == *again);
  EXPECT_EQ(cv::norm(decodedRgb(*a), rgb, cv::NORM_INF), 0.0);
}

TEST(FramePng, WalksBottomUpRowsUpwardsAndKeepsNoStateBetweenFrames) {
  cv::Mat picture = testPicture(64, 48), bottomUp;
  cv::flip(picture, bottomUp, 0);
  FramePngWriter writer(1);
  auto fromTopDown = writer.encode({picture.data, 64, 48, static_cast<std::ptrdiff_t>(picture.step[0])});
  auto other = writer.encode({bottomUp.data, 64, 48, static_cast<std::ptrdiff_t>(bottomUp.step[0])});
  auto fromBottomUp = writer.encode({bottomUp.ptr(47), 64, 48, -static_cast<std::ptrdiff_t>(bottomUp.step[0])});
  ASSERT_TRUE(fromTopDown.isOk() && other.isOk() && fromBottomUp.isOk());
  EXPECT_EQ(*fromTopDown, *fromBottomUp);
  EXPECT_NE(*fromTopDown, *other);
  EXPECT_EQ(cv::norm(decodedRgb(*other), bottomUp, cv::NORM_INF), 0.0);
  EXPECT_EQ(*FramePngWriter(1).encode({picture.data, 64, 48, static_cast<std::ptrdiff_t>(picture.step[0])}),
            *fromTopDown);
}

TEST(FramePng, CompressesTheFlatPartsAndRefusesAnEmptyImage) {
  cv::Mat flat(180, 320, CV_8UC3, cv::Scalar(90, 80, 70));
  auto png = FramePngWriter(1).encode({flat.data, 320, 180, static_cast<std::ptrdiff_t>(flat.step[0])});
  ASSERT_TRUE(png.isOk());
  EXPECT_LT(png->size(), flat.total() * 3 / 50);
  auto stored = FramePngWriter(0).encode({flat.data, 320, 180, static_cast<std::ptrdiff_t>(flat.step[0])});
  ASSERT_TRUE(stored.isOk());
  EXPECT_GT(stored->size(), flat.total() * 3);
  EXPECT_FALSE(FramePngWriter(1).encode({nullptr, 0, 0, 0}).isOk());
}

// What FramePngReader decodes, in BGR; empty when it refuses the file.
cv::Mat readerBgr(FramePngReader& reader, const std::string& png) {
  auto size = reader.size(png);
  if (!size.isOk()) return cv::Mat();
  cv::Mat bgr(size->height, size->width, CV_8UC3, cv::Scalar(1, 2, 3));
  if (!reader.decodeBgr(png, bgr.data, static_cast<std::ptrdiff_t>(bgr.step[0])).isOk()) return cv::Mat();
  return bgr;
}

TEST(FramePngReader, ReadsBackWhatTheWriterWroteAtEveryLevelAndSize) {
  FramePngReader reader;  // one reader for every file: it keeps no state between them
  for (cv::Size size : {cv::Size(1, 1), cv::Size(7, 3), cv::Size(320, 180)})
    for (int level : {0, 1, 6}) {
      cv::Mat rgb = testPicture(size.width, size.height), bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      auto png = FramePngWriter(level).encode({rgb.data, rgb.cols, rgb.rows, static_cast<std::ptrdiff_t>(rgb.step[0])});
      ASSERT_TRUE(png.isOk());
      cv::Mat back = readerBgr(reader, *png);
      ASSERT_EQ(back.size(), bgr.size()) << size << " level " << level;
      EXPECT_EQ(cv::norm(back, bgr, cv::NORM_INF), 0.0) << size << " level " << level;
    }
}

// libpng picks a filter per row (None, Sub, Up, Average, Paeth) and may split the data over
// several IDAT chunks: the reader undoes each as libpng itself does.
TEST(FramePngReader, ReadsLibpngsAdaptiveFiltersAsLibpngDoes) {
  cv::Mat picture(120, 200, CV_8UC3);
  for (int y = 0; y < picture.rows; ++y)
    for (int x = 0; x < picture.cols; ++x)
      picture.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x + y), static_cast<uchar>(3 * x), static_cast<uchar>(y * y / 7));
  cv::Mat noise = testPicture(200, 40);
  noise.copyTo(picture(cv::Rect(0, 80, 200, 40)));
  for (int strategy : {cv::IMWRITE_PNG_STRATEGY_DEFAULT, cv::IMWRITE_PNG_STRATEGY_FILTERED}) {
    std::vector<uchar> bytes;
    ASSERT_TRUE(cv::imencode(".png", picture, bytes, {cv::IMWRITE_PNG_COMPRESSION, 9, cv::IMWRITE_PNG_STRATEGY, strategy}));
    std::string png(bytes.begin(), bytes.end());
    FramePngReader reader;
    cv::Mat back = readerBgr(reader, png);
    ASSERT_FALSE(back.empty()) << "strategy " << strategy;
    EXPECT_EQ(cv::norm(back, cv::imdecode(bytes, cv::IMREAD_COLOR), cv::NORM_INF), 0.0) << "strategy " << strategy;
  }
}

TEST(FramePngReader, RefusesOtherKindsAndDamagedFiles) {
  FramePngReader reader;
  cv::Mat grey(10, 10, CV_8UC1, cv::Scalar(5)), rgba(10, 10, CV_8UC4, cv::Scalar(1, 2, 3, 4));
  for (const cv::Mat& other : {grey, rgba}) {
    std::vector<uchar> bytes;
    ASSERT_TRUE(cv::imencode(".png", other, bytes));
    EXPECT_FALSE(reader.size(std::string(bytes.begin(), bytes.end())).isOk()) << other.channels() << " channels";
  }
  EXPECT_FALSE(reader.size("GIF89a").isOk());
  cv::Mat rgb = testPicture(32, 16);
  std::string png = *FramePngWriter(1).encode({rgb.data, 32, 16, static_cast<std::ptrdiff_t>(rgb.step[0])});
  cv::Mat out(16, 32, CV_8UC3);
  std::string flipped = png;
  flipped[png.size() / 2] ^= 0x10;  // inside IDAT: its CRC no longer matches
  EXPECT_FALSE(reader.decodeBgr(flipped, out.data, static_cast<std::ptrdiff_t>(out.step[0])).isOk());
  EXPECT_FALSE(reader.decodeBgr(png.substr(0, png.size() - 20), out.data, static_cast<std::ptrdiff_t>(out.step[0])).isOk());
  EXPECT_TRUE(reader.decodeBgr(png, out.data, static_cast<std::ptrdiff_t>(out.step[0])).isOk());
}

TEST(PhaseFile, PathsNameTheActorAfterTheFirst) {
  EXPECT_EQ(phaseFilePath(0, "scholar", 3), "primary/phase-03.json");
  EXPECT_EQ(phaseFilePath(1, "lady", 0), "primary/lady-phase-00.json");
}

TEST(PhaseFile, PlanIndexRoundTrips) {
  PlanIndex index;
  index.planner = "biased";
  index.actors.push_back({"scholar", {{"primary/phase-00.json", 0, 2.5}, {"primary/phase-01.json", 2.5, 4}}});
  index.actors.push_back({"lady", {{"primary/lady-phase-00.json", 1, 3}}});
  const std::string text = planIndexJson(index);
  auto back = planIndexFromJson(text);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(planIndexJson(*back), text);
  ASSERT_EQ(back->actors.size(), 2u);
  EXPECT_EQ(back->actors[0].phases[1].file, "primary/phase-01.json");
  EXPECT_DOUBLE_EQ(back->actors[1].phases[0].t1, 3);
  EXPECT_FALSE(planIndexFromJson("not json").isOk());
}

TEST(PhaseFile, SummaryAndWaypointsReadBackWhatWasWritten) {
  PhaseInfo info{"scholar", 1, 1, 2, 2.0, 4.0, "plain", {"near_arm", "far_arm"}};
  PhasePlan plan;
  plan.outcome = PhaseOutcome::kSolved;
  Waypoint a, b;
  a.q[0] = 0.5;
  b.q[0] = 1.5;
  b.q[1] = 0.25;
  a.swingForward = {true, false};
  b.swingForward = {false, true};
  plan.waypoints = {a, b};
  AttemptRecord attempt;
  attempt.iterations = 42;
  attempt.collisionChecks = 99;
  attempt.solved = true;
  plan.attempts = {attempt};
  const std::string text = phaseFileJson(info, plan);

  auto summary = readPhaseSummary(text);
  ASSERT_TRUE(summary.isOk());
  EXPECT_EQ(summary->actor, "scholar");
  EXPECT_EQ(summary->phase, 1);
  EXPECT_EQ(summary->planner, "plain");
  EXPECT_DOUBLE_EQ(summary->stats.at("iterations"), 42);
  EXPECT_DOUBLE_EQ(summary->stats.at("collision_checks"), 99);
  EXPECT_NEAR(summary->stats.at("pelvis_path_length_m"), std::hypot(1.0, 0.25), 1e-12);

  auto waypoints = readPhaseWaypoints(text);
  ASSERT_TRUE(waypoints.isOk());
  ASSERT_EQ(waypoints->size(), 2u);
  EXPECT_EQ((*waypoints)[1].q, b.q);
  EXPECT_EQ((*waypoints)[1].swingForward, b.swingForward);
  EXPECT_FALSE(readPhaseWaypoints("{}").isOk());
}

TEST(FramesFile, IndexRoundTripsAndRefusesOtherFiles) {
  EXPECT_EQ(framePath(0), "frames/00001.png");
  EXPECT_EQ(framePath(250), "frames/00251.png");
  FramesIndex index{25, 1280, 720, {framePath(0), framePath(1)}};
  auto back = framesIndexFromJson(framesIndexJson(index));
  ASSERT_TRUE(back.isOk());
  EXPECT_EQ(back->files, index.files);
  EXPECT_EQ(back->width, 1280);
  EXPECT_DOUBLE_EQ(back->fps, 25);
  EXPECT_FALSE(framesIndexFromJson(R"({"files": [1, 2]})").isOk());
  EXPECT_FALSE(framesIndexFromJson(R"([])").isOk());
}

TEST(TrajectoryFile, FacingRoundTripsAndDefaultsToRight) {
  Trajectory t;
  t.actor = "scholar";
  t.fps = 25;
  for (int facing : {1, -1}) {
    TrajectoryFrame f;
    f.t = facing < 0 ? 0.04 : 0.0;
    f.facing = facing;
    t.frames.push_back(f);
  }
  const std::string text = trajectoryToJson(t);
  auto back = trajectoryFromJson(text);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->frames[0].facing, 1);
  EXPECT_EQ(back->frames[1].facing, -1);
  std::string bad = text;
  const size_t at = bad.rfind("\"facing\":-1");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 12, "\"facing\":0 ");
  EXPECT_FALSE(trajectoryFromJson(bad).isOk());
}

// One joint with a triangle part, for motion.json's outlines.
Actor oneTriangleActor() {
  Actor a;
  a.name = "tri";
  a.layer = "stage";
  for (int id = 1; id <= kJointCount; ++id) {
    Joint j;
    j.id = id;
    j.name = "j" + std::to_string(id);
    j.parent = id == 1 ? 0 : 1;
    if (id == 1) j.part.outline = {{0.1, 0.0}, {0.3, 0.0}, {0.3, 0.2}};
    a.puppet.joints.push_back(j);
  }
  return a;
}

TEST(MotionFile, FacingIsWrittenPerFrameWithTheMirroredOutlines) {
  Scene scene;
  const Actor actor = oneTriangleActor();
  Configuration q{};
  q[0] = 1.0, q[1] = 0.5;
  const std::vector<TimedConfiguration> frames{{0.0, q}, {0.04, q}};
  const std::string text = motionFileJson(
      25, {motionActorJson(scene, actor, frames, nlohmann::json::object(), nlohmann::json::object(), {1, -1})});
  const nlohmann::json file = nlohmann::json::parse(text);
  const nlohmann::json& entry = file["actors"][0];
  EXPECT_EQ(entry["frames"][0]["facing"], 1);
  EXPECT_EQ(entry["frames"][1]["facing"], -1);
  // Facing right the triangle lies right of the pelvis (x 1.1 .. 1.3); facing left, mirrored
  // about x = 1 and in reverse order: (0.7, 0.7), (0.7, 0.5), (0.9, 0.5).
  EXPECT_NEAR(entry["frames"][0]["parts"]["j1"][1][0].get<double>(), 1.3, 1e-12);
  const nlohmann::json mirrored = entry["frames"][1]["parts"]["j1"];
  ASSERT_EQ(mirrored.size(), 3u);
  EXPECT_NEAR(mirrored[0][0].get<double>(), 0.7, 1e-12);
  EXPECT_NEAR(mirrored[0][1].get<double>(), 0.7, 1e-12);
  EXPECT_NEAR(mirrored[2][0].get<double>(), 0.9, 1e-12);
  auto back = motionFileFromJson(text);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->actors[0].facings, (std::vector<int>{1, -1}));
  EXPECT_EQ(back->actors[0].frames[1].q, q);  // the puppet's own angles, whatever the facing
}

TEST(MotionFile, Version2HoldsEveryActorAndIsWhatDumpingTheWholeObjectGives) {
  Scene scene;
  Actor first = oneTriangleActor(), second = oneTriangleActor();
  second.name = "other";
  Configuration q{};
  q[0] = 1.0, q[1] = 0.5;
  const std::vector<TimedConfiguration> frames{{0.0, q}, {0.1, q}};
  const std::string a = motionActorJson(scene, first, frames, nlohmann::json::object(), nlohmann::json::object());
  const std::string b = motionActorJson(scene, second, frames, nlohmann::json::object(), {{"x", 1.5}});
  const std::string text = motionFileJson(10, {a, b});
  const nlohmann::json file = nlohmann::json::parse(text);
  EXPECT_EQ(file["format"], "shadowplay-motion/2");
  EXPECT_EQ(file["fps"], 10);
  ASSERT_EQ(file["actors"].size(), 2u);
  EXPECT_EQ(file.dump() + "\n", text);  // canonical: the same bytes as dumping the parsed object
  auto back = motionFileFromJson(text);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  ASSERT_EQ(back->actors.size(), 2u);
  EXPECT_EQ(back->find("other")->walk.at("x"), 1.5);
  EXPECT_EQ(back->find("nobody"), nullptr);
  // Version 1 (one actor at the top level) is refused with the format named.
  auto old = motionFileFromJson(R"({"format":"shadowplay-motion/1","actor":"tri","fps":10,"frames":[]})");
  ASSERT_FALSE(old.isOk());
  EXPECT_NE(old.status().message().find("shadowplay-motion/2"), std::string::npos);
}

TEST(MotionFile, PoseAtInterpolatesBetweenFramesAndHoldsTheEnds) {
  MotionActor m;
  Configuration q0{}, q1{};
  q1[0] = 1.0;
  m.frames = {{1.0, q0}, {2.0, q1}};
  m.facings = {1, -1};
  int facing = 0;
  EXPECT_EQ(m.poseAt(0.0, &facing)[0], 0.0);
  EXPECT_EQ(facing, 1);
  EXPECT_DOUBLE_EQ(m.poseAt(1.25, &facing)[0], 0.25);
  EXPECT_EQ(facing, 1);
  EXPECT_DOUBLE_EQ(m.poseAt(1.75, &facing)[0], 0.75);
  EXPECT_EQ(facing, -1);
  EXPECT_EQ(m.poseAt(2.0)[0], 1.0);
  EXPECT_EQ(m.poseAt(9.0, &facing)[0], 1.0);
  EXPECT_EQ(facing, -1);
}

}  // namespace
}  // namespace sp
