// Writes a frame sequence to a video file with OpenCV's VideoWriter (H.264 in MP4, or
// MPEG-4 Part 2 when H.264 cannot be opened), checking that every frame landed.
#pragma once

#include <string>
#include <vector>

#include "pipeline/status.h"

namespace sp {

struct VideoSettings;

// How an encode went.
struct EncodeResult {
  std::string codec;    // "h264" or "mpeg4"
  int frames = 0;       // frames written and read back
  std::string warning;  // set when the encoder fell back
};

// Encodes the PNG frames (all the same size) into `path` (.mp4 or .webm) at `fps`. Writes
// to a temporary name and renames it into place; fails (never writes nothing silently) when
// no encoder opens or the file holds fewer frames than given. `quality` 1..100 maps to the
// encoder's constant rate factor. `maxWidth` > 0 downscales (for previews).
StatusOr<EncodeResult> encodeVideo(const std::vector<std::string>& framePaths, const std::string& path,
                                   double fps, int quality, int maxWidth = 0);

// The x264 constant rate factor for a quality 1..100 (100 -> 12, 1 -> 45).
int crfForQuality(int quality);

}  // namespace sp
