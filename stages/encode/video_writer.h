// Writes a frame sequence to a video file with OpenCV's VideoWriter (H.264 in MP4, or
// MPEG-4 Part 2 when H.264 cannot be opened), checking that every frame landed.
#pragma once

#include <string>
#include <vector>

#include "pipeline/status.h"

namespace sp {

// How an encode went.
struct EncodeResult {
  std::string codec;    // "h264" or "mpeg4"
  int frames = 0;       // frames written and read back
  std::string warning;  // set when the encoder fell back
};

// Encodes the PNG frames (all the same size) into the MP4 file `path` at `fps`. Writes
// to a temporary name and renames it into place; fails (never writes nothing silently) when
// no encoder opens or the file holds fewer frames than given. `maxWidth` > 0 downscales (for
// previews). The encoder runs at its defaults: OpenCV 4.6's writer ignores encoder options
// (OPENCV_FFMPEG_WRITER_OPTIONS), so neither a per-scene quality nor the encoder's thread
// count can be set; x264 runs with its own frame threads, and the bytes of two encodes of the
// same frames were seen to differ (the decoded frame count never does).
StatusOr<EncodeResult> encodeVideo(const std::vector<std::string>& framePaths, const std::string& path,
                                   double fps, int maxWidth = 0);

}  // namespace sp
