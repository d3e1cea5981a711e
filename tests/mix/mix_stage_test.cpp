// The mix stage on its files alone: scene.json's audio and frames.json in, mix.wav and
// mix.json out (a fake file system; the clips are WAVs made here).
#include "formats/frames_file.h"
#include "formats/mix_file.h"
#include "formats/scene_file.h"
#include "stages/mix/mix_stage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "formats/audio_file.h"
#include "pipeline/hash.h"
#include "pipeline/scene_model.h"
#include "stages/parse/parse_stage.h"
#include "stages/render/render_stage.h"

namespace sp {

namespace {

class MixStageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    DecodedAudio tone;
    tone.rate = 22050;
    tone.channels = 1;
    for (int i = 0; i < 22050; ++i) tone.samples.push_back(static_cast<float>(0.5 * std::sin(6.2832 * 440 * i / 22050.0)));
    fs.files["sound/tone.wav"] = *encodeWavFloat(tone);
    scene.name = "tiny";
    scene.audio = {{"sound/tone.wav", sha256Of("sound/tone.wav"), 0.5, -6, 0.1, 0.1},
                   {"sound/tone.wav", sha256Of("sound/tone.wav"), 1.0, 0, 0, 0}};
    writeScene();
    nlohmann::json frames = {{"fps", 25}, {"files", nlohmann::json::array()}};
    for (int i = 0; i < 50; ++i) frames["files"].push_back("frames/" + std::to_string(i) + ".png");
    (void)fs.writeFileAtomic("out/tiny/" + std::string(kFramesIndexJson), frames.dump());
  }
  std::string sha256Of(const std::string& path) { return sha256Hex(fs.files[path]); }
  void writeScene() { (void)fs.writeFileAtomic("out/tiny/" + std::string(kSceneJson), sceneToJson(scene)); }
  std::string key() {
    auto parts = stage->keyParts(ctx);
    EXPECT_TRUE(parts.isOk());
    return parts.isOk() ? nlohmann::json(*parts).dump() : "";
  }

  FakeFileSystem fs;
  Scene scene;
  BuildOptions options;
  SilentProgress progress;
  StageContext ctx{fs, "tiny.yaml", "out/tiny", options, progress, {}, {}, {}};
  std::unique_ptr<Stage> stage = makeMixStage();
};

}  // namespace

TEST_F(MixStageTest, WritesTheFilmsLengthOfSoundAndItsLevels) {
  ASSERT_TRUE(stage->run(ctx).isOk());
  EXPECT_EQ(stage->outputs(ctx), (std::vector<std::string>{kMixWav, kMixJson}));
  auto wav = decodeAudio(fs.files["out/tiny/mix.wav"]);
  ASSERT_TRUE(wav.isOk());
  EXPECT_EQ(wav->rate, 48000);
  EXPECT_EQ(wav->channels, 2);
  EXPECT_EQ(wav->frames(), 2 * 48000);  // 50 frames at 25 fps
  auto mix = nlohmann::json::parse(fs.files["out/tiny/mix.json"]);
  EXPECT_EQ(mix["clips"].size(), 2u);
  EXPECT_EQ(mix["waveform"].size(), static_cast<size_t>(kWaveformPoints));
  EXPECT_TRUE(mix["faded_at_end"].get<bool>());  // the second clip runs to 2.0 s and past
  EXPECT_LE(mix["peak_dbfs"].get<double>(), -1.0);
  EXPECT_EQ(mix["waveform"][0].get<double>(), 0.0);  // silence before the first clip
  // The same inputs give the same bytes.
  std::string before = fs.files["out/tiny/mix.wav"];
  ASSERT_TRUE(stage->run(ctx).isOk());
  EXPECT_TRUE(before == fs.files["out/tiny/mix.wav"]);
}

TEST_F(MixStageTest, KeysOnTheClipsAndTheFilmsLengthOnly) {
  std::string k = key();
  scene.captions = {{0.5, 1.0, "not the mix's business"}};
  scene.video.quality = 40;
  writeScene();
  EXPECT_EQ(key(), k);
  scene.audio[0].gain = -9;
  writeScene();
  EXPECT_NE(key(), k);
}

TEST_F(MixStageTest, RefusesAClipThatChangedAfterParse) {
  fs.files["sound/tone.wav"] += "x";
  Status status = stage->run(ctx);
  ASSERT_FALSE(status.isOk());
  EXPECT_NE(status.message().find("changed after parse read it"), std::string::npos) << status.message();
}

TEST_F(MixStageTest, ASilentSceneHasNoMixFile) {
  scene.audio.clear();
  writeScene();
  fs.files["out/tiny/mix.wav"] = "old";
  ASSERT_TRUE(stage->run(ctx).isOk());
  EXPECT_EQ(stage->outputs(ctx), (std::vector<std::string>{kMixJson}));
  EXPECT_FALSE(fs.exists("out/tiny/mix.wav"));
}

}  // namespace sp
