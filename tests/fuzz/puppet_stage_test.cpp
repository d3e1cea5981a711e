// The scene the parse fuzzer's puppet inputs are parsed through: it parses with the shipped
// puppet (else every puppet input would stop at the scene), and it checks the puppet against
// itself (a key frame beyond a joint's limits, an arm-swing group over a joint it lacks).
#include <gtest/gtest.h>

#include "../test_support.h"
#include "tests/fuzz/shipped_files.h"

namespace sp {
namespace {

class PuppetStageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fuzz::addShippedFiles(sp::testing::sourceDir(), fs);
    fs.files[kStage] = sp::testing::readAll(sp::testing::sourceDir() + "/tests/fuzz/puppet-stage.yaml");
  }

  // The stage's parse with the puppet file holding `puppet`: "ok", or the error.
  std::string parseWithPuppet(const std::string& puppet) {
    fs.files[kPuppet] = puppet;
    ParseDeps deps;
    auto scene = parseSceneFile(fs, kStage, deps);
    return scene.isOk() ? "ok" : scene.status().message();
  }

  static constexpr const char* kStage = "fuzz/puppet-stage.yaml";
  static constexpr const char* kPuppet = "puppets/scholar/puppet.yaml";
  FakeFileSystem fs;
};

TEST_F(PuppetStageTest, ParsesWithTheShippedPuppet) { EXPECT_EQ(parseWithPuppet(fs.files[kPuppet]), "ok"); }

TEST_F(PuppetStageTest, ChecksTheKeyFramesAgainstThePuppetsJointLimits) {
  std::string puppet = fs.files[kPuppet];
  const std::string thigh = "limits: [-60, 70]";  // joint 7's, the first thigh
  ASSERT_NE(puppet.find(thigh), std::string::npos);
  puppet.replace(puppet.find(thigh), thigh.size(), "limits: [-60, 30]");  // the key frames ask for 40
  const std::string error = parseWithPuppet(puppet);
  EXPECT_NE(error, "ok");
  EXPECT_NE(error.find("fuzz/puppet-stage.yaml:"), std::string::npos) << error;  // located at the key frame
}

}  // namespace
}  // namespace sp
