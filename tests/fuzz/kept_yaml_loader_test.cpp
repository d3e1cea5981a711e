// The fuzz harness's YAML cache: the shipped files' trees parsed once and handed out again, an
// input's text parsed afresh, and a parse over kept trees the same as a fresh one, also after
// inputs that stopped the parse half-way through those trees.
#include "tests/fuzz/kept_yaml_loader.h"
#include "tests/fuzz/shipped_files_test.h"

namespace sp {
namespace {

class KeptYamlLoaderTest : public fuzz::ShippedFilesTest {
 protected:
  void SetUp() override {
    ShippedFilesTest::SetUp();
    for (auto* file : {kScene, kPuppet}) kept.keep(file, fs.files[file]);
  }
  void useCache(ParseDeps& deps) override { deps.yaml = &kept; }

  fuzz::KeptYamlLoader kept;
};

TEST_F(KeptYamlLoaderTest, KeptFilesAreParsedOnceAndInputsEveryTime) {
  const std::string shipped = parse(kScene, fs.files[kScene], false);
  ASSERT_EQ(shipped.rfind("error", 0), std::string::npos) << shipped;
  EXPECT_EQ(parse(kScene, fs.files[kScene], true), shipped);
  EXPECT_EQ(kept.parsed(), 2);  // the scene and the puppet
  EXPECT_EQ(parse(kScene, fs.files[kScene], true), shipped);
  EXPECT_EQ(kept.parsed(), 2);
  // An input in place of the puppet file is parsed; the scene's tree is the kept one.
  std::string puppet = fs.files[kPuppet];
  std::string bent = puppet;
  bent.replace(bent.find("limits: [-25, 25]"), 17, "limits: [-25, 24]");
  std::string fresh = parse(kPuppet, bent, false);
  EXPECT_NE(fresh, shipped);
  EXPECT_EQ(parse(kPuppet, bent, true), fresh);
  EXPECT_EQ(kept.parsed(), 3);
  EXPECT_EQ(parse(kPuppet, bent, true), fresh);
  EXPECT_EQ(kept.parsed(), 4);
}

TEST_F(KeptYamlLoaderTest, KeptTreesAnswerAsFreshOnesAfterInputsThatFailedPartWay) {
  const std::string scene = fs.files[kScene], puppet = fs.files[kPuppet];
  // Inputs that stop the parse at different places: in the puppet's joints, at a missing key
  // looked up in the scene's tree, in the key frames after the puppet, at malformed YAML.
  const std::vector<std::pair<std::string, std::string>> inputs = {
      {kPuppet, edited(puppet, "parent: 1", "parent: 2")},
      {kPuppet, edited(puppet, "pixels_per_metre: 1200", "pixels_per_metre: -1")},
      {kPuppet, edited(puppet, "name: scholar", "nmae: scholar")},
      {kScene, edited(scene, "fps: 25", "fps: 25\n  colour: 3")},
      {kScene, edited(scene, "x: 2.7", "x: 9")},
      {kScene, edited(scene, "screen:", "screen: [")},
      {kPuppet, edited(puppet, "joints:", "joints: {")},
  };
  std::vector<std::string> fresh;
  for (auto& [file, text] : inputs) {
    fresh.push_back(parse(file, text, false));
    EXPECT_EQ(fresh.back().rfind("error: ", 0), 0u) << file << ": " << fresh.back();
  }
  const std::string shipped = parse(kScene, scene, false);
  for (int round = 0; round < 2; ++round) {
    for (size_t i = 0; i < inputs.size(); ++i) {
      EXPECT_EQ(parse(inputs[i].first, inputs[i].second, true), fresh[i]) << i;
      EXPECT_EQ(parse(kScene, scene, true), shipped) << i;
    }
  }
}

}  // namespace
}  // namespace sp
