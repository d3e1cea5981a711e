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

// A trak with a handler of `handler` and a sample table counting `samples` (stsz or stz2).
std::string track(const std::string& handler, uint32_t samples, const char* table = "stsz") {
  std::string hdlr = box("hdlr", std::string(8, '\0') + handler + std::string(12, '\0'));
  std::string sizes = box(table, std::string(4, '\0') + big(0, 4) + big(samples, 4));
  return box("trak", headerBox("tkhd", 0, 1, 2) +
                         box("mdia", headerBox("mdhd", 0, 1, 2) + hdlr + box("minf", box("stbl", sizes))));
}

TEST(Mp4VideoSamples, CountsTheVideoTracksSamplesNotTheSoundsOrSubtitles) {
  std::string file = box("ftyp", "isom\0\0\0\0") +
                     box("moov", headerBox("mvhd", 0, 1, 2) + track("soun", 470) + track("vide", 251) +
                                     track("text", 6)) +
                     box("mdat", "payload");
  auto samples = mp4VideoSamples(file);
  ASSERT_TRUE(samples.isOk()) << samples.status().message();
  EXPECT_EQ(*samples, 251);
  auto compact = mp4VideoSamples(box("moov", track("vide", 25, "stz2")));
  ASSERT_TRUE(compact.isOk());
  EXPECT_EQ(*compact, 25);
}

TEST(Mp4VideoSamples, NoVideoTrackOrABrokenBoxIsAnError) {
  EXPECT_FALSE(mp4VideoSamples(box("moov", track("soun", 10))).isOk());
  EXPECT_FALSE(mp4VideoSamples("").isOk());
  std::string file = box("moov", track("vide", 10));
  file[3] = static_cast<char>(file[3] + 4);
  EXPECT_FALSE(mp4VideoSamples(file).isOk());
}

}  // namespace sp
