#include "stages/encode/mp4_times.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace sp {

namespace {

std::string big(uint64_t v, int bytes) {
  std::string out;
  for (int i = bytes - 1; i >= 0; --i) out += static_cast<char>((v >> (8 * i)) & 0xff);
  return out;
}

std::string box(const std::string& type, const std::string& body) { return big(8 + body.size(), 4) + type + body; }

// A full box with version, zero flags, two times and a trailing field.
std::string headerBox(const std::string& type, int version, uint64_t created, uint64_t modified) {
  int width = version == 1 ? 8 : 4;
  return box(type, std::string(1, static_cast<char>(version)) + std::string(3, '\0') + big(created, width) +
                       big(modified, width) + big(0x11223344, 4));
}

}  // namespace

TEST(ClearMp4Times, ZeroesMovieTrackAndMediaHeaderTimesOnly) {
  std::string ftyp = box("ftyp", "isom\0\0\0\0");
  std::string moov = box("moov", headerBox("mvhd", 0, 0xE1234567, 0xE1234568) +
                                     box("trak", headerBox("tkhd", 1, 0x1E1234567ull, 0x1E1234568ull) +
                                                     box("mdia", headerBox("mdhd", 0, 7, 8))));
  std::string mdat = box("mdat", "\xE1\x23\x45\x67payload");
  std::string file = ftyp + moov + mdat;
  std::string expected = ftyp +
                         box("moov", headerBox("mvhd", 0, 0, 0) +
                                         box("trak", headerBox("tkhd", 1, 0, 0) + box("mdia", headerBox("mdhd", 0, 0, 0)))) +
                         mdat;
  auto changed = clearMp4Times(file);
  ASSERT_TRUE(changed.isOk()) << changed.status().message();
  EXPECT_EQ(*changed, 3);
  EXPECT_EQ(file, expected);
}

TEST(ClearMp4Times, ReadsSixtyFourBitBoxSizes) {
  std::string mvhd = headerBox("mvhd", 0, 5, 6);
  std::string moov = big(1, 4) + "moov" + big(16 + mvhd.size(), 8) + mvhd;
  auto changed = clearMp4Times(moov);
  ASSERT_TRUE(changed.isOk());
  EXPECT_EQ(*changed, 1);
}

TEST(ClearMp4Times, BoxRunningPastItsParentIsAnError) {
  std::string file = box("moov", headerBox("mvhd", 0, 5, 6));
  file[3] = static_cast<char>(file[3] + 4);  // the moov claims four more bytes than there are
  auto changed = clearMp4Times(file);
  ASSERT_FALSE(changed.isOk());
  EXPECT_NE(changed.status().message().find("runs past its parent"), std::string::npos);
}

TEST(ClearMp4Times, TruncatedHeaderBoxIsAnError) {
  std::string file = box("moov", box("mvhd", std::string(6, '\0')));
  auto changed = clearMp4Times(file);
  ASSERT_FALSE(changed.isOk());
  EXPECT_NE(changed.status().message().find("too short"), std::string::npos);
}

}  // namespace sp
