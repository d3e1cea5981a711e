#include "stages/mix/mixer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp {

namespace {

constexpr double kTau = 6.283185307179586;

DecodedAudio monoSine(int rate, double hz, double seconds, double amplitude = 0.5) {
  DecodedAudio a;
  a.rate = rate;
  a.channels = 1;
  a.samples.resize(static_cast<size_t>(seconds * rate));
  for (size_t i = 0; i < a.samples.size(); ++i) a.samples[i] = static_cast<float>(amplitude * std::sin(kTau * hz * i / rate));
  return a;
}

// Upward zero crossings of the left channel, from frame `from` to `to`.
int crossings(const DecodedAudio& a, long from, long to) {
  int n = 0;
  for (long f = from + 1; f < to; ++f)
    if (a.samples[static_cast<size_t>(2 * (f - 1))] < 0 && a.samples[static_cast<size_t>(2 * f)] >= 0) ++n;
  return n;
}

float peakOf(const DecodedAudio& a, long from, long to) {
  float p = 0;
  for (long f = from; f < to; ++f) p = std::max(p, std::fabs(a.samples[static_cast<size_t>(2 * f)]));
  return p;
}

}  // namespace

TEST(Mixer, ResamplesToFortyEightKilohertzStereoKeepingPitchAndLength) {
  auto converted = toMixFormat(monoSine(44100, 1000, 1.0));
  ASSERT_TRUE(converted.isOk()) << converted.status().message();
  EXPECT_EQ(converted->rate, 48000);
  EXPECT_EQ(converted->channels, 2);
  EXPECT_NEAR(converted->frames(), 48000, 2);
  EXPECT_NEAR(crossings(*converted, 0, converted->frames()), 1000, 1);
  for (long f = 0; f < converted->frames(); ++f)
    ASSERT_EQ(converted->samples[static_cast<size_t>(2 * f)], converted->samples[static_cast<size_t>(2 * f + 1)]);
}

TEST(Mixer, PlacesAClipAtItsStartWithItsGain) {
  PlacedClip clip{monoSine(48000, 500, 0.5, 0.5), 1.25, -6.0206, 0, 0};
  auto mix = mixClips({clip}, 3.0);
  ASSERT_TRUE(mix.isOk());
  EXPECT_EQ(mix->audio.frames(), 3 * 48000);
  EXPECT_EQ(peakOf(mix->audio, 0, 60000), 0.0f);  // silence before 1.25 s
  EXPECT_NEAR(peakOf(mix->audio, 60000, 84000), 0.25f, 1e-3);  // -6 dB of 0.5
  EXPECT_EQ(peakOf(mix->audio, 84001, 3 * 48000), 0.0f);  // padded with silence after
  EXPECT_FALSE(mix->fadedAtEnd);
  EXPECT_EQ(mix->limiter.limitedFrames, 0);
}

TEST(Mixer, FadesInAndOutLinearly) {
  DecodedAudio dc;  // a constant signal shows the fade's shape directly
  dc.rate = 48000;
  dc.channels = 1;
  dc.samples.assign(48000, 0.5f);
  auto mix = mixClips({PlacedClip{dc, 0, 0, 0.5, 0.25}}, 1.0);
  ASSERT_TRUE(mix.isOk());
  auto at = [&](long f) { return mix->audio.samples[static_cast<size_t>(2 * f)]; };
  EXPECT_EQ(at(0), 0.0f);
  EXPECT_NEAR(at(12000), 0.25f, 1e-4);  // half way through the fade-in
  EXPECT_NEAR(at(30000), 0.5f, 1e-6);
  EXPECT_NEAR(at(48000 - 6000), 0.25f, 1e-3);  // half way through the 12000-sample fade-out
  EXPECT_NEAR(at(48000 - 3000), 0.125f, 1e-3);  // three quarters through it
  EXPECT_NEAR(at(47999), 0.0f, 1e-6);
}

TEST(Mixer, CutsAClipLongerThanTheFilmAndFadesTheEnd) {
  auto mix = mixClips({PlacedClip{monoSine(48000, 300, 5.0), 0, 0, 0, 0}}, 2.0, 0.5);
  ASSERT_TRUE(mix.isOk());
  EXPECT_EQ(mix->audio.frames(), 96000);
  EXPECT_TRUE(mix->fadedAtEnd);
  EXPECT_NEAR(peakOf(mix->audio, 0, 48000), 0.5f, 1e-3);
  EXPECT_LT(peakOf(mix->audio, 95800, 96000), 0.01f);  // faded to silence at the end
}

TEST(Mixer, SumsClipsAndLimitsTheirPeak) {
  PlacedClip a{monoSine(48000, 200, 1.0, 0.8), 0, 0, 0, 0};
  PlacedClip b{monoSine(48000, 200, 1.0, 0.8), 0, 0, 0, 0};
  auto mix = mixClips({a, b}, 1.0);
  ASSERT_TRUE(mix.isOk());
  EXPECT_NEAR(mix->peakBeforeLimiter, 1.6f, 1e-3);
  EXPECT_LE(mix->peak, LimiterSettings{}.ceiling);
  EXPECT_GT(mix->limiter.limitedFrames, 0);
}

}  // namespace sp
