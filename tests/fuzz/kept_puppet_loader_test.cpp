// The fuzz harness's puppet cache: the shipped puppet built once and handed out again (with the
// files its build read) while its file holds the shipped text; an input in place of the puppet
// file built afresh every time, and every answer the same as a fresh parse's.
#include "tests/fuzz/kept_puppet_loader.h"
#include "tests/fuzz/shipped_files_test.h"

namespace sp {
namespace {

class KeptPuppetLoaderTest : public fuzz::ShippedFilesTest {
 protected:
  void SetUp() override {
    ShippedFilesTest::SetUp();
    kept.keep(kPuppet, fs.files[kPuppet]);
  }
  void useCache(ParseDeps& deps) override { deps.puppets = &kept; }

  fuzz::KeptPuppetLoader kept;
};

TEST_F(KeptPuppetLoaderTest, TheShippedPuppetIsBuiltOnceAndAnswersAsAFreshBuild) {
  const std::string scene = fs.files[kScene];
  const std::string shipped = parse(kScene, scene, false);
  ASSERT_EQ(shipped.rfind("error", 0), std::string::npos) << shipped;
  ASSERT_NE(shipped.find(".png\n"), std::string::npos);  // the puppet's images are among the files
  EXPECT_EQ(parse(kScene, scene, true), shipped);
  EXPECT_EQ(kept.built(), 1);
  // Inputs in place of the scene: the kept puppet, answering as a fresh build.
  const std::string moved = edited(scene, "x: 2.7", "x: 2.6");
  EXPECT_EQ(parse(kScene, moved, true), parse(kScene, moved, false));
  EXPECT_EQ(parse(kScene, scene, true), shipped);
  EXPECT_EQ(kept.built(), 1);
}

TEST_F(KeptPuppetLoaderTest, AnInputInPlaceOfThePuppetFileIsBuiltEveryTime) {
  const std::string puppet = fs.files[kPuppet];
  const std::string bent = edited(puppet, "limits: [-25, 25]", "limits: [-25, 24]");
  const std::string broken = edited(puppet, "parent: 1", "parent: 2");
  const std::string fresh = parse(kPuppet, bent, false), freshBroken = parse(kPuppet, broken, false);
  EXPECT_EQ(freshBroken.rfind("error: ", 0), 0u) << freshBroken;
  EXPECT_EQ(parse(kPuppet, bent, true), fresh);
  EXPECT_EQ(kept.built(), 1);
  EXPECT_EQ(parse(kPuppet, broken, true), freshBroken);
  EXPECT_EQ(kept.built(), 2);
  EXPECT_EQ(parse(kPuppet, bent, true), fresh);
  EXPECT_EQ(kept.built(), 3);
  // The shipped text again: built once, then kept.
  EXPECT_EQ(parse(kPuppet, puppet, true), parse(kPuppet, puppet, false));
  EXPECT_EQ(parse(kPuppet, puppet, true), parse(kPuppet, puppet, false));
  EXPECT_EQ(kept.built(), 4);
}

}  // namespace
}  // namespace sp
