#include "formats/audio_file.h"

#include <gtest/gtest.h>
#include <sndfile.h>

#include <cmath>

#include "pipeline/file_system.h"
#include "tests/test_support.h"

namespace sp {

namespace {

// Writes a 440 Hz tone with libsndfile in `format` to a file and returns its bytes ("" if the
// format cannot be written).
std::string toneFile(const std::string& dir, const std::string& name, int format, int rate) {
  std::string path = dir + "/" + name;
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = 2;
  info.format = format;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!f) return "";
  std::vector<float> s(static_cast<size_t>(rate) * 2);
  for (size_t i = 0; i < s.size() / 2; ++i) s[2 * i] = s[2 * i + 1] = static_cast<float>(0.5 * std::sin(6.2831853 * 440 * i / rate));
  sf_writef_float(f, s.data(), rate);
  sf_close(f);
  return testing::readAll(path);
}

}  // namespace

TEST(AudioFile, KnowsTheExtensionsItReads) {
  for (const char* name : {"a.wav", "b.FLAC", "c.ogg", "d.opus", "e.mp3", "dir.x/f.oga"}) EXPECT_TRUE(isKnownAudioExtension(name)) << name;
  for (const char* name : {"a.m4a", "b.aiff", "noext", "dir.wav/file", "c.txt"}) EXPECT_FALSE(isKnownAudioExtension(name)) << name;
}

TEST(AudioFile, WritesAndReadsAFloatWav) {
  DecodedAudio a;
  a.rate = 48000;
  a.channels = 2;
  for (int i = 0; i < 1000; ++i) a.samples.push_back(static_cast<float>(i % 7) / 8.0f - 0.4f);
  auto bytes = encodeWavFloat(a);
  ASSERT_TRUE(bytes.isOk());
  auto again = encodeWavFloat(a);
  EXPECT_EQ(*bytes, *again) << "the same samples give the same bytes";
  auto back = decodeAudio(*bytes);
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->rate, 48000);
  EXPECT_EQ(back->channels, 2);
  EXPECT_EQ(back->samples, a.samples);
}

// Debian 12's libsndfile (1.2.0) decodes every format the scene format promises.
TEST(AudioFile, DecodesFlacOggVorbisOpusAndMp3) {
  std::string dir = testing::makeTempDir();
  struct Case {
    const char* name;
    int format;
    int rate;
  } cases[] = {{"t.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 44100},
               {"t.ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS, 44100},
               {"t.opus", SF_FORMAT_OGG | SF_FORMAT_OPUS, 48000},
               {"t.mp3", SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III, 44100}};
  for (auto& c : cases) {
    std::string bytes = toneFile(dir, c.name, c.format, c.rate);
    ASSERT_FALSE(bytes.empty()) << c.name << " could not be written";
    auto decoded = decodeAudio(bytes);
    ASSERT_TRUE(decoded.isOk()) << c.name << ": " << decoded.status().message();
    EXPECT_EQ(decoded->rate, c.rate) << c.name;
    EXPECT_EQ(decoded->channels, 2) << c.name;
    EXPECT_NEAR(static_cast<double>(decoded->frames()) / c.rate, 1.0, 0.06) << c.name;
    float peak = 0;
    for (float v : decoded->samples) peak = std::max(peak, std::fabs(v));
    EXPECT_NEAR(peak, 0.5f, 0.08f) << c.name;
  }
  RealFileSystem fs;
  (void)fs.removeTree(dir);
}

TEST(AudioFile, RefusesEmptyAndCorruptBytes) {
  auto empty = decodeAudio("");
  ASSERT_FALSE(empty.isOk());
  EXPECT_EQ(empty.status().message(), "the file is empty");
  auto garbage = decodeAudio(std::string(4000, 'x'));
  ASSERT_FALSE(garbage.isOk());
  EXPECT_NE(garbage.status().message().find("does not decode as sound"), std::string::npos) << garbage.status().message();
  // A WAV header that promises samples but is cut right after it.
  DecodedAudio a;
  a.rate = 48000;
  a.channels = 1;
  a.samples.assign(100, 0.25f);
  std::string header = encodeWavFloat(a)->substr(0, 40);
  EXPECT_FALSE(decodeAudio(header).isOk());
}

}  // namespace sp
