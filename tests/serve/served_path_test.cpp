#include "serve/served_path.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/test_support.h"

namespace sp {
namespace {

class ServedPathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = testing::makeTempDir();
    root = dir + "/out";
    std::filesystem::create_directories(root + "/frames");
    std::ofstream(root + "/frames/00001.png") << "png";
    std::ofstream(dir + "/secret.txt") << "secret";
    ::symlink((dir + "/secret.txt").c_str(), (root + "/leak.txt").c_str());
    ::symlink("frames/00001.png", (root + "/inside.png").c_str());
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string dir, root;
};

TEST_F(ServedPathTest, ServesARegularFileUnderTheRoot) {
  auto path = servedPath(root, "frames/00001.png");
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(*path, std::filesystem::canonical(root + "/frames/00001.png").string());
}

TEST_F(ServedPathTest, FollowsASymlinkThatStaysInside) { EXPECT_TRUE(servedPath(root, "inside.png").has_value()); }

TEST_F(ServedPathTest, RefusesEverythingThatLeavesTheRootOrIsNoFile) {
  for (const char* bad : {"../secret.txt", "frames/../../secret.txt", "/etc/passwd", "leak.txt", "frames", "missing.png",
                          "", "frames/./../../secret.txt"})
    EXPECT_FALSE(servedPath(root, bad).has_value()) << bad;
}

}  // namespace
}  // namespace sp
