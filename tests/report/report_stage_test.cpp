// The report stage on a FakeFileSystem: what the page shows with few or many upstream files,
// the contact sheet, and "ran" vs "cached" between two reports.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "pipeline/stage_engine.h"
#include "stages/parse/parse_stage.h"
#include "stages/report/report_html.h"
#include "stages/report/report_stage.h"
#include "tests/report/report_test_support.h"

namespace sp {
namespace {

class ReportStageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs.writeFileAtomic("out/tiny/scene.json", sceneToJson(testing::smallScene())).isOk());
    ASSERT_TRUE(fs.writeFileAtomic(StageEngine::stampPath("out/tiny", "parse"),
                                   testing::stampJson("parse", {"scene.json"}, 0.25)).isOk());
  }
  // Runs the report stage once; returns report.html.
  std::string runReport() {
    StageContext ctx{fs, "tiny.yaml", "out/tiny", options, *progress, {}, {}, {}};
    Status s = stage->run(ctx);
    EXPECT_TRUE(s.isOk()) << s.message();
    auto html = fs.readFile("out/tiny/report.html");
    EXPECT_TRUE(html.isOk());
    return html.isOk() ? *html : "";
  }
  // Adds render's record with `n` frames of 320 x 180.
  void addFrames(int n) {
    std::vector<std::string> names;
    for (int i = 1; i <= n; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frames/%05d.png", i);
      names.push_back(name);
      ASSERT_TRUE(fs.writeFileAtomic(std::string("out/tiny/") + name, testing::solidPng(320, 180, 8 * i, 50, 200)).isOk());
    }
    ASSERT_TRUE(fs.writeFileAtomic(StageEngine::stampPath("out/tiny", "render"), testing::stampJson("render", names, 3.5)).isOk());
  }

  FakeFileSystem fs;
  BuildOptions options;
  std::unique_ptr<Progress> progress = std::make_unique<SilentProgress>();
  std::unique_ptr<Stage> stage =
      makeReportStage({"parse", "primary", "secondary", "legs", "render", "encode"});
};

TEST_F(ReportStageTest, WithOnlyTheParsedSceneSaysWhatIsMissing) {
  std::string html = runReport();
  EXPECT_NE(html.find("<h1>tiny</h1>"), std::string::npos);
  EXPECT_NE(html.find("No video"), std::string::npos);
  EXPECT_NE(html.find("No frames"), std::string::npos);
  EXPECT_NE(html.find("No primary phases"), std::string::npos);
  EXPECT_NE(html.find("No per-frame motion"), std::string::npos);
  EXPECT_NE(html.find("no record (not built)"), std::string::npos);
  EXPECT_EQ(html.find("class=\"pelvis-path\""), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_FALSE(fs.exists("out/tiny/contact-sheet.png"));
  StageContext ctx{fs, "tiny.yaml", "out/tiny", options, *progress, {}, {}, {}};
  EXPECT_EQ(stage->outputs(ctx), (std::vector<std::string>{"report.html", "report.json"}));
}

TEST_F(ReportStageTest, ShowsMotionPhasesFramesAndVideo) {
  ASSERT_TRUE(fs.writeFileAtomic("out/tiny/motion.json", testing::motionJson(21)).isOk());
  ASSERT_TRUE(fs.writeFileAtomic("out/tiny/primary/plan.json",
      R"({"actors":[{"name":"scholar","phases":[{"file":"primary/phase-00.json","t0":0.0,"t1":2.0}]}]})").isOk());
  ASSERT_TRUE(fs.writeFileAtomic("out/tiny/primary/phase-00.json",
      R"({"actor":"scholar","phase":0,"planner":"biased","stats":{"iterations":47,"waypoints":74,"path_length":13.75,"time":"see build.log"}})").isOk());
  ASSERT_TRUE(fs.writeFileAtomic("out/tiny/primary/timings.json", R"({"primary/phase-00.json": 0.0196})").isOk());
  addFrames(30);
  ASSERT_TRUE(fs.writeFileAtomic("out/tiny/tiny.mp4", "mp4 bytes").isOk());
  ASSERT_TRUE(fs.writeFileAtomic(StageEngine::stampPath("out/tiny", "encode"),
                                 testing::stampJson("encode", {"tiny.mp4", "encode.json"}, 1.0)).isOk());
  std::string html = runReport();
  EXPECT_NE(html.find("<video id=\"film\" controls preload=\"metadata\" src=\"tiny.mp4\">"), std::string::npos);
  EXPECT_NE(html.find("<img class=\"sheet\" src=\"contact-sheet.png\""), std::string::npos);
  EXPECT_NE(html.find("From <code>motion.json</code>"), std::string::npos);
  EXPECT_NE(html.find("class=\"joint joint-5\""), std::string::npos);
  EXPECT_NE(html.find("class=\"pelvis-path\""), std::string::npos);
  EXPECT_NE(html.find("<th>iterations</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>47</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>13.750</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>wall seconds</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>0.020</td>"), std::string::npos);
  EXPECT_EQ(html.find("see build.log"), std::string::npos) << "non-numeric stats are left out";
  EXPECT_NE(html.find("<td>3.500</td>"), std::string::npos) << "render's last run time";

  auto sheet = fs.readFile("out/tiny/contact-sheet.png");
  ASSERT_TRUE(sheet.isOk());
  cv::Mat img = cv::imdecode(cv::Mat(1, static_cast<int>(sheet->size()), CV_8U, sheet->data()), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  // 12 of 30 frames, 4 columns x 3 rows of 240 x 135 tiles with 6 px gaps and 18 px labels.
  EXPECT_EQ(img.cols, 4 * 246 + 6);
  EXPECT_EQ(img.rows, 3 * (135 + 18 + 6) + 6);
  // The first tile is frame 1's colour, the last tile frame 30's.
  cv::Vec3b first = img.at<cv::Vec3b>(6 + 60, 6 + 120), last = img.at<cv::Vec3b>(6 + 2 * 159 + 60, 6 + 3 * 246 + 120);
  EXPECT_EQ(first[0], 8);
  EXPECT_EQ(last[0], 240);
}

TEST_F(ReportStageTest, MarksStagesThatRanSinceTheLastReport) {
  addFrames(2);
  std::string first = runReport();
  EXPECT_EQ(first.find("class=\"cached\""), std::string::npos) << "first report: every recorded stage is new";
  std::string second = runReport();
  EXPECT_EQ(second.find("<span class=\"ran\">"), std::string::npos) << second;
  ASSERT_TRUE(fs.writeFileAtomic(StageEngine::stampPath("out/tiny", "render"),
                                 testing::stampJson("render", {"frames/00001.png", "frames/00002.png"}, 4.0)).isOk());
  std::string third = runReport();
  EXPECT_NE(third.find("render</td><td class=\"name\"><span class=\"ran\">ran"), std::string::npos) << third;
  EXPECT_NE(third.find("parse</td><td class=\"name\"><span class=\"cached\">cached"), std::string::npos);
}

TEST_F(ReportStageTest, KeyFollowsTheUpstreamRecords) {
  StageContext ctx{fs, "tiny.yaml", "out/tiny", options, *progress, {}, {}, {}};
  auto before = stage->keyParts(ctx);
  ASSERT_TRUE(before.isOk());
  EXPECT_EQ(before->at("stamp render"), "none");
  addFrames(1);
  auto after = stage->keyParts(ctx);
  ASSERT_TRUE(after.isOk());
  EXPECT_NE(after->at("stamp render"), "none");
  EXPECT_EQ(after->at("stamp parse"), before->at("stamp parse"));
  // parse reran (new time) with the same outputs: the report's key stays.
  ASSERT_TRUE(fs.writeFileAtomic(StageEngine::stampPath("out/tiny", "parse"),
                                 testing::stampJson("parse", {"scene.json"}, 9.0)).isOk());
  auto rerun = stage->keyParts(ctx);
  ASSERT_TRUE(rerun.isOk());
  EXPECT_EQ(*rerun, *after);
}

TEST_F(ReportStageTest, RefusesAMotionFileWithShortFrames) {
  ASSERT_TRUE(fs.writeFileAtomic("out/tiny/motion.json", R"({"format":"shadowplay-motion/2","fps":10,"actors":[{"actor":"scholar","frames":[{"t":0,"q":[1,2]}]}]})").isOk());
  StageContext ctx{fs, "tiny.yaml", "out/tiny", options, *progress, {}, {}, {}};
  Status s = stage->run(ctx);
  EXPECT_FALSE(s.isOk());
  EXPECT_NE(s.message().find("motion.json"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace sp
