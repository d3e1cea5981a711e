#include "pipeline/build_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "pipeline/file_system.h"

namespace sp {

TEST(BuildLock, SecondHolderIsRefusedWithTheFirstOnesPid) {
  char tmpl[] = "/tmp/sp_lock_test_XXXXXX";
  std::string dir = ::mkdtemp(tmpl);
  BuildLock first, second;
  ASSERT_TRUE(first.acquire(dir, false).isOk());
  Status s = second.acquire(dir, false);
  EXPECT_EQ(s.code(), StatusCode::kFailed);
  EXPECT_NE(s.message().find("another build (pid " + std::to_string(::getpid()) + ")"), std::string::npos)
      << s.message();
  first.release();
  EXPECT_TRUE(second.acquire(dir, false).isOk());
  second.release();
  RealFileSystem fs;
  (void)fs.removeTree(dir);
}

TEST(BuildLock, WaiterGetsTheLockWhenTheHolderLetsGo) {
  char tmpl[] = "/tmp/sp_lock_test_XXXXXX";
  std::string dir = ::mkdtemp(tmpl);
  BuildLock first;
  ASSERT_TRUE(first.acquire(dir, false).isOk());
  static bool waited = false;
  std::thread releaser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    first.release();
  });
  BuildLock second;
  Status s = second.acquire(dir, true, [](const std::string&) { waited = true; });
  releaser.join();
  EXPECT_TRUE(s.isOk());
  EXPECT_TRUE(waited);
  RealFileSystem fs;
  (void)fs.removeTree(dir);
}

}  // namespace sp
