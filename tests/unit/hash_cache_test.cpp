// The stat cache: an unchanged file is answered from its stat, any change of size, mtime or
// inode makes it read again, and entries as new as the cache file are not trusted.
#include "pipeline/hash_cache.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <thread>
#include <vector>

#include "../test_support.h"
#include "pipeline/hash.h"

namespace sp {
namespace {

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Sets a file's mtime `secondsAgo` in the past.
void ageFile(const std::string& path, int secondsAgo) {
  timespec times[2];
  clock_gettime(CLOCK_REALTIME, &times[0]);
  times[0].tv_sec -= secondsAgo;
  times[1] = times[0];
  ASSERT_EQ(utimensat(AT_FDCWD, path.c_str(), times, 0), 0);
}

class HashCacheTest : public ::testing::Test {
 protected:
  std::string dir = sp::testing::makeTempDir();
  std::string file = dir + "/frame.png";
  std::string cache = dir + "/.hash-cache.json";
  RealFileSystem fs;
};

TEST_F(HashCacheTest, AnUnchangedFileIsNotReadAgainAfterReloading) {
  writeText(file, "abcdef");
  ageFile(file, 10);
  {
    HashCache hashes(fs, cache);
    auto h = hashes.hashFile(file);
    ASSERT_TRUE(h.isOk());
    EXPECT_EQ(*h, sha256Hex("abcdef"));
    EXPECT_EQ(*hashes.hashFile(file), *h);
    EXPECT_EQ(hashes.filesHashed(), 1);
    ASSERT_TRUE(hashes.save().isOk());
  }
  HashCache again(fs, cache);
  EXPECT_EQ(*again.hashFile(file), sha256Hex("abcdef"));
  EXPECT_EQ(again.filesHashed(), 0);
}

TEST_F(HashCacheTest, AnEditOfTheSameSizeOrATruncationIsSeen) {
  writeText(file, "abcdef");
  ageFile(file, 20);
  {
    HashCache hashes(fs, cache);
    ASSERT_TRUE(hashes.hashFile(file).isOk());
    ASSERT_TRUE(hashes.save().isOk());
  }
  writeText(file, "abcdeX");  // same size, new mtime
  ageFile(file, 10);
  {
    HashCache hashes(fs, cache);
    EXPECT_EQ(*hashes.hashFile(file), sha256Hex("abcdeX"));
    EXPECT_EQ(hashes.filesHashed(), 1);
    ASSERT_TRUE(hashes.save().isOk());
  }
  ASSERT_EQ(truncate(file.c_str(), 3), 0);
  ageFile(file, 10);  // the same mtime as before, a different size
  HashCache hashes(fs, cache);
  EXPECT_EQ(*hashes.hashFile(file), sha256Hex("abc"));
  EXPECT_EQ(hashes.filesHashed(), 1);
}

TEST_F(HashCacheTest, AFileReplacedByARenameIsSeen) {
  writeText(file, "abcdef");
  ageFile(file, 10);
  {
    HashCache hashes(fs, cache);
    ASSERT_TRUE(hashes.hashFile(file).isOk());
    ASSERT_TRUE(hashes.save().isOk());
  }
  writeText(dir + "/other", "ghijkl");
  ASSERT_EQ(std::rename((dir + "/other").c_str(), file.c_str()), 0);
  ageFile(file, 10);  // same size, same mtime: only the inode tells
  HashCache hashes(fs, cache);
  EXPECT_EQ(*hashes.hashFile(file), sha256Hex("ghijkl"));
}

TEST_F(HashCacheTest, AnEntryAsNewAsTheCacheIsCheckedAgain) {
  writeText(file, "abcdef");  // mtime now: the cache file written next is not older
  {
    HashCache hashes(fs, cache);
    ASSERT_TRUE(hashes.hashFile(file).isOk());
    ASSERT_TRUE(hashes.save().isOk());
  }
  ageFile(cache, -5);  // the cache file's mtime in the future keeps the entry...
  {
    HashCache hashes(fs, cache);
    ASSERT_TRUE(hashes.hashFile(file).isOk());
    EXPECT_EQ(hashes.filesHashed(), 0);
  }
  ageFile(cache, 30);  // ...and one older than the file's drops it
  HashCache hashes(fs, cache);
  ASSERT_TRUE(hashes.hashFile(file).isOk());
  EXPECT_EQ(hashes.filesHashed(), 1);
}

TEST_F(HashCacheTest, AMissingFileIsAnErrorAndAnUnreadableCacheStartsEmpty) {
  writeText(cache, "{not json");
  HashCache hashes(fs, cache);
  EXPECT_FALSE(hashes.hashFile(dir + "/none").isOk());
  writeText(file, "x");
  EXPECT_EQ(*hashes.hashFile(file), sha256Hex("x"));
}

TEST(HashCacheFake, EditsThroughTheFakeAreSeen) {
  FakeFileSystem fs;
  fs.files["a"] = "one";
  HashCache hashes(fs, "cache.json");
  EXPECT_EQ(*hashes.hashFile("a"), sha256Hex("one"));
  fs.files["a"] = "two";
  EXPECT_EQ(*hashes.hashFile("a"), sha256Hex("two"));
  EXPECT_EQ(hashes.filesHashed(), 2);
}

TEST_F(HashCacheTest, AFileTheStageHashedAsItWroteItIsNotReadBack) {
  WrittenHashes written;
  auto told = writeFileAndRecordHash(fs, written, file, "frame bytes");
  ASSERT_TRUE(told.isOk());
  EXPECT_EQ(*told, sha256Hex("frame bytes"));
  HashCache hashes(fs, cache);
  auto h = hashes.hashFile(file, &written);
  ASSERT_TRUE(h.isOk());
  EXPECT_EQ(*h, sha256Hex("frame bytes"));
  EXPECT_EQ(hashes.filesHashed(), 0);
}

TEST_F(HashCacheTest, AFileChangedAfterTheStageWroteItIsReadAgain) {
  WrittenHashes written;
  ASSERT_TRUE(writeFileAndRecordHash(fs, written, file, "frame bytes").isOk());
  writeText(file, "edited, and longer");  // another size: another stat
  HashCache hashes(fs, cache);
  auto h = hashes.hashFile(file, &written);
  ASSERT_TRUE(h.isOk());
  EXPECT_EQ(*h, sha256Hex("edited, and longer"));
  EXPECT_EQ(hashes.filesHashed(), 1);
}

TEST_F(HashCacheTest, WrittenHashesAreKeptFromSeveralThreads) {
  WrittenHashes written;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) {
        const std::string path = dir + "/f" + std::to_string(t) + "-" + std::to_string(i);
        ASSERT_TRUE(writeFileAndRecordHash(fs, written, path, path).isOk());
      }
    });
  for (auto& thread : threads) thread.join();
  HashCache hashes(fs, cache);
  for (int t = 0; t < 4; ++t)
    for (int i = 0; i < 50; ++i) {
      const std::string path = dir + "/f" + std::to_string(t) + "-" + std::to_string(i);
      EXPECT_EQ(*hashes.hashFile(path, &written), sha256Hex(path));
    }
  EXPECT_EQ(hashes.filesHashed(), 0);
}

}  // namespace
}  // namespace sp
