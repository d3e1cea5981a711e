#include "pipeline/file_system.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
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

TEST_F(RealFileSystemTest, UnsyncedAtomicWriteAlsoReplacesThroughATempFile) {
  std::string path = dir_ + "/build.log";
  ASSERT_TRUE(fs_.writeFileAtomic(path, "old log").isOk());
  struct stat before {};
  ASSERT_EQ(::stat(path.c_str(), &before), 0);
  ASSERT_TRUE(fs_.writeFileAtomicUnsynced(path, "new log").isOk());
  struct stat after {};
  ASSERT_EQ(::stat(path.c_str(), &after), 0);
  EXPECT_EQ(*fs_.readFile(path), "new log");
  EXPECT_NE(after.st_ino, before.st_ino);  // renamed into place, not rewritten where a reader could see half
  EXPECT_EQ(fs_.listDir(dir_), std::vector<std::string>{"build.log"});
  EXPECT_EQ(fs_.writeFileAtomicUnsynced(dir_ + "/no/such/build.log", "x").code(), StatusCode::kIoError);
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

// ---- hostile input (issue 19): only regular files of a bounded size are read ----

TEST_F(RealFileSystemTest, RefusesFoldersDevicesAndFifosWithoutReading) {
  ASSERT_TRUE(fs_.makeDirs(dir_ + "/folder").isOk());
  auto folder = fs_.readFile(dir_ + "/folder");
  ASSERT_FALSE(folder.isOk());
  EXPECT_EQ(folder.status().message(), "cannot read '" + dir_ + "/folder': it is a folder, not a regular file");
  auto device = fs_.readFile("/dev/zero");
  ASSERT_FALSE(device.isOk());
  EXPECT_EQ(device.status().message(), "cannot read '/dev/zero': it is a character device, not a regular file");
  std::string fifo = dir_ + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto pipe = fs_.readFile(fifo);  // no writer: this must not wait
  ASSERT_FALSE(pipe.isOk());
  EXPECT_EQ(pipe.status().message(), "cannot read '" + fifo + "': it is a FIFO (named pipe), not a regular file");
}

TEST_F(RealFileSystemTest, RefusesAFileOverTheLimitByItsSize) {
  std::string path = dir_ + "/big";
  ASSERT_TRUE(fs_.writeFileAtomic(path, std::string(5000, 'x')).isOk());
  EXPECT_EQ(fs_.readFile(path, 5000)->size(), 5000u);
  auto big = fs_.readFile(path, 4999);
  ASSERT_FALSE(big.isOk());
  EXPECT_EQ(big.status().message(), "cannot read '" + path + "': it is 5.0 kB; the limit for this file is 5.0 kB");
  EXPECT_EQ(readErrorReason(big.status(), path), "it is 5.0 kB; the limit for this file is 5.0 kB");
}

TEST_F(RealFileSystemTest, ReadsFilesThatReportNoSize) {
  auto status = fs_.readFile("/proc/self/status");  // size 0 in stat, yet has text
  ASSERT_TRUE(status.isOk()) << status.status().message();
  EXPECT_NE(status->find("Name:"), std::string::npos);
}

TEST_F(RealFileSystemTest, FreeSpaceOfAFolder) {
  auto free = fs_.freeSpace(dir_);
  ASSERT_TRUE(free.isOk());
  EXPECT_GT(*free, 0u);
  EXPECT_FALSE(fs_.freeSpace(dir_ + "/missing").isOk());
}

TEST(FakeFileSystemTest, SpecialFilesFoldersAndLimits) {
  FakeFileSystem fs;
  fs.files["a/b.txt"] = "hello";
  fs.specialFiles["dev/zero"] = "a character device";
  EXPECT_EQ(fs.readFile("dev/zero").status().message(), "cannot read 'dev/zero': it is a character device, not a regular file");
  EXPECT_EQ(fs.readFile("a").status().message(), "cannot read 'a': it is a folder, not a regular file");
  EXPECT_FALSE(fs.readFile("a/b.txt", 4).isOk());
  EXPECT_EQ(*fs.readFile("a/b.txt", 5), "hello");
}

TEST(FormatBytes, SaysSizesInWords) {
  EXPECT_EQ(formatBytes(12), "12 bytes");
  EXPECT_EQ(formatBytes(5000), "5.0 kB");
  EXPECT_EQ(formatBytes(64'000'000), "64 MB");
  EXPECT_EQ(formatBytes(1'500'000'000), "1.5 GB");
}

}  // namespace sp
