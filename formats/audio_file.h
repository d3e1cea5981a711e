// Sound files through libsndfile: the parse stage checks that a clip decodes, the mix stage
// decodes it, and the mix is written as a WAV file, all from bytes in memory (the FileSystem
// interface reads and writes the files).
#pragma once

#include <string>
#include <vector>

#include "pipeline/status.h"

namespace sp {

// Decoded sound: interleaved samples in [-1, 1] at `rate`, `channels` per frame.
struct DecodedAudio {
  int rate = 0;
  int channels = 0;
  std::vector<float> samples;  // frames * channels
  std::string format;          // what libsndfile found, e.g. "WAV", "FLAC", "OGG/VORBIS", "MPEG/MP3"

  long frames() const { return channels > 0 ? static_cast<long>(samples.size()) / channels : 0; }
};

// True when the file name ends in an extension shadowplay reads (.wav, .flac, .ogg, .oga,
// .opus, .mp3, any case).
bool isKnownAudioExtension(const std::string& path);
// Decodes the whole file. Fails with a message (no path in it) when the bytes are empty, are
// not a format libsndfile knows, or hold no frames.
StatusOr<DecodedAudio> decodeAudio(const std::string& bytes);
// A WAV file (32-bit float samples) holding `audio`.
StatusOr<std::string> encodeWavFloat(const DecodedAudio& audio);

}  // namespace sp
