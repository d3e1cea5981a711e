#include "pipeline/file_system.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

namespace sp {

class RealFileSystemTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/sp_fs_test_XXXXXX";
    dir_ = ::mkdtemp(tmpl);
  }
  void TearDown() override { (void)fs_.removeTree(dir_); }
  RealFileSystem fs_;
  std::string dir_;
};

TEST_F(RealFileSystemTest, AtomicWriteReplacesAndLeavesNoTempFile) {
  std::string path = dir_ + "/a.txt";
  ASSERT_TRUE(fs_.writeFileAtomic(path, "first").isOk());
  ASSERT_TRUE(fs_.writeFileAtomic(path, "second").isOk());
  EXPECT_EQ(*fs_.readFile(path), "second");
  EXPECT_EQ(fs_.listDir(dir_), std::vector<std::string>{"a.txt"});
}

TEST_F(RealFileSystemTest, WriteIntoMissingFolderFailsWithMessage) {
  Status s = fs_.writeFileAtomic(dir_ + "/no/such/a.txt", "x");
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("cannot write"), std::string::npos);
}

TEST_F(RealFileSystemTest, MakeDirsListAndRemove) {
  ASSERT_TRUE(fs_.makeDirs(dir_ + "/x/y").isOk());
  EXPECT_TRUE(fs_.exists(dir_ + "/x/y"));
  ASSERT_TRUE(fs_.removeTree(dir_ + "/x").isOk());
  EXPECT_FALSE(fs_.exists(dir_ + "/x"));
  EXPECT_TRUE(fs_.removeFile(dir_ + "/missing").isOk());
}

TEST(FakeFileSystem, SimulatedCrashKeepsTheOldFileAndLeavesATempFile) {
  FakeFileSystem fs;
  ASSERT_TRUE(fs.writeFileAtomic("out/a", "old").isOk());
  fs.crashOnWrite(1);
  EXPECT_EQ(fs.writeFileAtomic("out/a", "new contents").code(), StatusCode::kInterrupted);
  EXPECT_EQ(*fs.readFile("out/a"), "old");
  EXPECT_EQ(fs.listDir("out"), (std::vector<std::string>{"a", std::string("a") + kTempMarker + "1"}));
}

TEST(PathHelpers, ParentJoinStem) {
  EXPECT_EQ(parentDir("a/b/c.yaml"), "a/b");
  EXPECT_EQ(parentDir("c.yaml"), ".");
  EXPECT_EQ(joinPath("out", "bridge"), "out/bridge");
  EXPECT_EQ(joinPath("out/", "bridge"), "out/bridge");
  EXPECT_EQ(fileStem("scenes/bridge.yaml"), "bridge");
}

}  // namespace sp

#include "pipeline/unit_cache.h"

namespace sp {

TEST(UnitCache, FreshOnlyWithSameKeyAndIntactOutput) {
  FakeFileSystem fs;
  UnitCache cache(fs, "out/s", "render");
  ASSERT_TRUE(fs.writeFileAtomic("out/s/frames/00001.png", "pixels").isOk());
  EXPECT_FALSE(cache.fresh("00001", "k1", "frames/00001.png"));
  ASSERT_TRUE(cache.record("00001", "k1", "frames/00001.png").isOk());
  EXPECT_TRUE(cache.fresh("00001", "k1", "frames/00001.png"));
  EXPECT_FALSE(cache.fresh("00001", "k2", "frames/00001.png"));
  fs.files["out/s/frames/00001.png"] = "pixe";  // truncated by hand
  EXPECT_FALSE(cache.fresh("00001", "k1", "frames/00001.png"));
}

}  // namespace sp
