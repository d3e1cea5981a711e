#include "pipeline/written_frames.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace sp {

namespace {

FramePixels pixelsOf(int width, int height, unsigned char value) {
  FramePixels p;
  p.width = width;
  p.height = height;
  p.rgb.assign(3 * static_cast<size_t>(width) * static_cast<size_t>(height), value);
  return p;
}

FileStat statOf(long long size, long long mtimeNs, unsigned long long inode) {
  FileStat s;
  s.size = size;
  s.mtimeNs = mtimeNs;
  s.inode = inode;
  return s;
}

}  // namespace

TEST(WrittenFrames, HandsOverWhatWasKeptOnceAndThenForgetsIt) {
  WrittenFrames frames(1000);
  ASSERT_TRUE(frames.add("out/frames/00001.png", statOf(90, 5, 7), pixelsOf(4, 2, 42)));
  EXPECT_EQ(frames.bytesHeld(), 24u);
  auto taken = frames.take("out/frames/00001.png", statOf(90, 5, 7));
  ASSERT_TRUE(taken.has_value());
  EXPECT_EQ(taken->width, 4);
  EXPECT_EQ(taken->height, 2);
  EXPECT_EQ(taken->rgb, pixelsOf(4, 2, 42).rgb);
  EXPECT_EQ(frames.taken(), 1u);
  EXPECT_EQ(frames.bytesHeld(), 0u);
  EXPECT_FALSE(frames.take("out/frames/00001.png", statOf(90, 5, 7)).has_value());
  EXPECT_FALSE(frames.take("out/frames/00002.png", statOf(90, 5, 7)).has_value());
  EXPECT_EQ(frames.taken(), 1u);
}

TEST(WrittenFrames, AFileChangedSinceItsWriteIsNotTakenFromMemory) {
  WrittenFrames frames(1000);
  for (FileStat changed : {statOf(91, 5, 7), statOf(90, 6, 7), statOf(90, 5, 8)}) {
    ASSERT_TRUE(frames.add("f.png", statOf(90, 5, 7), pixelsOf(2, 2, 1)));
    EXPECT_FALSE(frames.take("f.png", changed).has_value());
    EXPECT_EQ(frames.bytesHeld(), 0u) << "a stale entry is dropped";
  }
  EXPECT_EQ(frames.taken(), 0u);
}

TEST(WrittenFrames, KeepsNoMoreThanItsBudget) {
  WrittenFrames frames(100);
  EXPECT_TRUE(frames.hasRoomFor(100));
  EXPECT_FALSE(frames.hasRoomFor(101));
  ASSERT_TRUE(frames.add("a.png", statOf(1, 1, 1), pixelsOf(4, 5, 0)));   // 60 bytes
  EXPECT_FALSE(frames.hasRoomFor(60));
  EXPECT_FALSE(frames.add("b.png", statOf(1, 1, 2), pixelsOf(4, 5, 0)));  // 120 > 100: not kept
  EXPECT_FALSE(frames.take("b.png", statOf(1, 1, 2)).has_value());
  EXPECT_EQ(frames.bytesHeld(), 60u);
  // Writing a.png again replaces its entry: its old bytes do not count twice.
  EXPECT_TRUE(frames.add("a.png", statOf(1, 2, 1), pixelsOf(5, 6, 0)));  // 90 bytes
  EXPECT_EQ(frames.bytesHeld(), 90u);
  ASSERT_TRUE(frames.take("a.png", statOf(1, 2, 1)).has_value());
  EXPECT_TRUE(frames.add("b.png", statOf(1, 1, 2), pixelsOf(4, 5, 0)));  // room again
}

TEST(WrittenFrames, WritersOnSeveralThreadsKeepEveryFrameThatFits) {
  WrittenFrames frames(3 * 4 * 4 * 100);
  std::vector<std::thread> writers;
  for (int t = 0; t < 4; ++t)
    writers.emplace_back([&frames, t] {
      for (int i = 0; i < 50; ++i)
        frames.add("f" + std::to_string(t * 50 + i), statOf(1, 1, 1), pixelsOf(4, 4, static_cast<unsigned char>(t)));
    });
  for (auto& w : writers) w.join();
  EXPECT_EQ(frames.bytesHeld(), 3u * 4 * 4 * 100) << "exactly the budget's 100 frames of 200";
  size_t found = 0;
  for (int i = 0; i < 200; ++i) found += frames.take("f" + std::to_string(i), statOf(1, 1, 1)).has_value();
  EXPECT_EQ(found, 100u);
}

}  // namespace sp
