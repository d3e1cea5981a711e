// The render stage through the stage engine: per-frame caching, re-rendering on a lantern
// change, only new frames when the film grows, and the frame files themselves.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "pipeline/file_system.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/parse/parse_stage.h"
#include "stages/render/render_stage.h"

namespace sp {
namespace {

class RenderStageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (std::filesystem::temp_directory_path() / ("render_stage_" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(dir_);
    std::ifstream in(std::string(SHADOWPLAY_SOURCE_DIR) + "/scenes/bridge.yaml");
    std::stringstream text;
    text << in.rdbuf();
    base_ = text.str();
    std::string src = SHADOWPLAY_SOURCE_DIR;
    replace("../puppets/", src + "/puppets/");
    replace("textures/wood.png", src + "/scenes/textures/wood.png");
    for (size_t at = 0; (at = base_.find("image: scenery/", at)) != std::string::npos; at += 7)
      base_.replace(at, 7, "image: " + src + "/scenes/");  // the carved scenery
    replace("resolution: [1280, 720]", "resolution: [192, 108]");
    replace("{t: 10, x: 2.85, y: 0.6}", "{t: 0.4, x: 0.45, y: 0.6}");
    for (size_t at = 0; (at = base_.find("file: sound/", at)) != std::string::npos; at += 6)
      base_.replace(at, 6, "file: " + src + "/scenes/");  // the soundtrack's clips
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void replace(const std::string& from, const std::string& to) {
    auto at = base_.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    base_.replace(at, from.size(), to);
  }
  void writeScene(const std::string& text) { std::ofstream(dir_ + "/small.yaml") << text; }

  // Builds parse + render on `fs`; returns the render stage's outcome.
  StageOutcome build(int jobs, FileSystem& fs) {
    SilentProgress progress;
    StageEngine engine(fs, progress);
    EXPECT_TRUE(engine.add(makeParseStage()).isOk());
    EXPECT_TRUE(engine.add(makeRenderStage(RenderPoseSource::kKeyFrames)).isOk());
    BuildOptions options;
    options.jobs = jobs;
    std::vector<StageOutcome> outcomes;
    Status s = engine.build(dir_ + "/small.yaml", dir_ + "/out/small", options, "", outcomes);
    EXPECT_TRUE(s.isOk()) << s.message();
    return outcomes.empty() ? StageOutcome{} : outcomes.back();
  }
  StageOutcome build(int jobs = 1) {
    RealFileSystem fs;
    return build(jobs, fs);
  }
  std::string note(const StageOutcome& o) { return o.notes.empty() ? "" : o.notes[0]; }
  std::string frameBytes(int number) {
    RealFileSystem fs;
    char name[64];
    std::snprintf(name, sizeof name, "/out/small/frames/%05d.png", number);
    auto bytes = fs.readFile(dir_ + name);
    return bytes.isOk() ? *bytes : "";
  }

  std::string dir_, base_;
};

TEST_F(RenderStageTest, CachesFramesAndRendersOnlyWhatChanged) {
  writeScene(base_);
  StageOutcome first = build();
  ASSERT_EQ(first.stage, "render");
  EXPECT_TRUE(first.ran);
  EXPECT_NE(note(first).find("rendered 11 of 11 frames"), std::string::npos) << note(first);
  std::string frame5 = frameBytes(5);
  ASSERT_FALSE(frame5.empty());
  EXPECT_EQ(frame5.substr(1, 3), "PNG");
  EXPECT_TRUE(frameBytes(12).empty());

  StageOutcome second = build();
  EXPECT_FALSE(second.ran) << second.reason;

  // Only the lantern's colour: every frame again.
  std::string warmer = base_;
  warmer.replace(warmer.find("colour: [1.0, 0.78, 0.46]"), 25, "colour: [1.0, 0.70, 0.40]");
  writeScene(warmer);
  StageOutcome recoloured = build(2);
  EXPECT_TRUE(recoloured.ran);
  EXPECT_NE(note(recoloured).find("rendered 11 of 11 frames"), std::string::npos) << note(recoloured);
  EXPECT_NE(frameBytes(5), frame5);

  // Back to the first colour, one more key frame at the end: the old frames are reused.
  std::string longer = base_;
  std::string last = "{t: 0.4, x: 0.45, y: 0.6}";
  longer.replace(longer.find(last), last.size(), last + "\n      - {t: 0.6, x: 0.5, y: 0.6}");
  writeScene(base_);
  build();
  writeScene(longer);
  StageOutcome extended = build(2);
  EXPECT_TRUE(extended.ran);
  EXPECT_NE(note(extended).find("rendered 5 of 16 frames (11 reused)"), std::string::npos) << note(extended);
  EXPECT_EQ(frameBytes(5), frame5) << "same frame, same bytes, whatever -j";

  // A damaged frame is noticed and re-rendered.
  std::ofstream(dir_ + "/out/small/frames/00003.png") << "not a png";
  StageOutcome repaired = build();
  EXPECT_TRUE(repaired.ran);
  EXPECT_NE(note(repaired).find("rendered 1 of 16 frames"), std::string::npos) << note(repaired);
}

// A file system whose disk is nearly full (the real one, with freeSpace() lying).
class NearlyFullDisk : public RealFileSystem {
 public:
  explicit NearlyFullDisk(std::uint64_t free) : free_(free) {}
  StatusOr<std::uint64_t> freeSpace(const std::string&) override { return free_; }

 private:
  std::uint64_t free_;
};

TEST_F(RenderStageTest, RefusesToStartWhenTheFramesWouldNotFitOnTheDisk) {
  writeScene(base_);
  // 11 frames of 192 x 108: about 31 kB each at half their raw size, 342 kB in all.
  NearlyFullDisk fs(300'000);
  SilentProgress progress;
  StageEngine engine(fs, progress);
  ASSERT_TRUE(engine.add(makeParseStage()).isOk());
  ASSERT_TRUE(engine.add(makeRenderStage(RenderPoseSource::kKeyFrames)).isOk());
  BuildOptions options;
  std::vector<StageOutcome> outcomes;
  Status s = engine.build(dir_ + "/small.yaml", dir_ + "/out/small", options, "", outcomes);
  ASSERT_FALSE(s.isOk());
  EXPECT_EQ(s.message(), dir_ + "/small.yaml: error: the film's 11 frames to render at 192 x 108 need about 342 kB, but '" +
                             dir_ + "/out/small' has 300 kB free; free some space, lower screen.resolution or choose "
                             "another --out");
  EXPECT_TRUE(frameBytes(1).empty()) << "nothing rendered";

  NearlyFullDisk roomy(400'000);  // enough: it renders
  StageEngine again(roomy, progress);
  ASSERT_TRUE(again.add(makeParseStage()).isOk());
  ASSERT_TRUE(again.add(makeRenderStage(RenderPoseSource::kKeyFrames)).isOk());
  outcomes.clear();
  EXPECT_TRUE(again.build(dir_ + "/small.yaml", dir_ + "/out/small", options, "", outcomes).isOk());
  EXPECT_FALSE(frameBytes(11).empty());
}

// The real file system, counting the writes that waited for the disk and those that did not.
class CountingDisk : public RealFileSystem {
 public:
  Status writeFileAtomic(const std::string& path, const std::string& bytes) override {
    count(path, synced);
    return RealFileSystem::writeFileAtomic(path, bytes);
  }
  Status writeFileAtomicUnsynced(const std::string& path, const std::string& bytes) override {
    count(path, unsynced);
    return RealFileSystem::writeFileAtomicUnsynced(path, bytes);
  }
  // Writes of frames and of their unit records, by whether they were synced.
  std::atomic<int> synced{0}, unsynced{0};

 private:
  static void count(const std::string& path, std::atomic<int>& n) {
    if (path.find("/frames/") != std::string::npos) ++n;
  }
};

TEST_F(RenderStageTest, WritesFramesAndTheirRecordsWithoutWaitingForTheDisk) {
  writeScene(base_);
  CountingDisk fs;
  ASSERT_TRUE(build(2, fs).ran);
  EXPECT_EQ(fs.unsynced.load(), 2 * 11) << "each of the 11 frames and its record";
  EXPECT_EQ(fs.synced.load(), 0);
}

TEST_F(RenderStageTest, AFrameOrRecordThatAPowerCutLostIsRenderedAgain) {
  // What an unsynced write can leave after a power cut: the renamed file, empty, or no file.
  writeScene(base_);
  ASSERT_TRUE(build().ran);
  const std::string out = dir_ + "/out/small/";
  std::filesystem::resize_file(out + "frames/00003.png", 0);
  std::filesystem::resize_file(out + ".units/render/frames/00006.png", 0);
  std::filesystem::remove(out + ".units/render/frames/00008.png");
  StageOutcome repaired = build();
  EXPECT_TRUE(repaired.ran);
  EXPECT_NE(note(repaired).find("rendered 3 of 11 frames (8 reused)"), std::string::npos) << note(repaired);
  EXPECT_EQ(frameBytes(3).substr(1, 3), "PNG");
  EXPECT_FALSE(build().ran) << "all fresh again";
}

}  // namespace
}  // namespace sp
