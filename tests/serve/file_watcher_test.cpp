#include "serve/file_watcher.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tests/test_support.h"

namespace sp {
namespace {

class FileWatcherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = testing::makeTempDir();
    std::ofstream(dir + "/scene.yaml") << "a";
    std::ofstream(dir + "/other.yaml") << "b";
    ASSERT_TRUE(watcher.ok());
    watcher.watch({dir + "/scene.yaml"});
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string dir;
  FileWatcher watcher;
};

TEST_F(FileWatcherTest, SeesAWriteInPlace) {
  EXPECT_FALSE(watcher.waitForChange(0));
  std::ofstream(dir + "/scene.yaml") << "changed";
  EXPECT_TRUE(watcher.waitForChange(2000));
  EXPECT_FALSE(watcher.waitForChange(50));  // one save is one change
}

TEST_F(FileWatcherTest, SeesASaveByRenameAsEditorsDo) {
  std::ofstream(dir + "/.scene.yaml.swp") << "new";
  std::rename((dir + "/.scene.yaml.swp").c_str(), (dir + "/scene.yaml").c_str());
  EXPECT_TRUE(watcher.waitForChange(2000));
}

TEST_F(FileWatcherTest, IgnoresOtherFilesInTheSameFolder) {
  std::ofstream(dir + "/other.yaml") << "changed";
  EXPECT_FALSE(watcher.waitForChange(200));
}

TEST_F(FileWatcherTest, WatchReplacesTheSet) {
  watcher.watch({dir + "/other.yaml"});
  std::ofstream(dir + "/scene.yaml") << "changed";
  EXPECT_FALSE(watcher.waitForChange(200));
  std::ofstream(dir + "/other.yaml") << "changed";
  EXPECT_TRUE(watcher.waitForChange(2000));
}

}  // namespace
}  // namespace sp
