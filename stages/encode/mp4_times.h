// Reproducible MP4 files: muxers stamp the wall-clock time into the movie, track and media
// headers (mvhd, tkhd, mdhd), so two encodes of the same frames differ in those bytes alone.
// clearMp4Times sets those times to zero ("unknown" in ISO/IEC 14496-12), as FFmpeg's
// muxer does by default, so the file depends only on the frames and the settings.
// mp4VideoSamples reads how many frames the video track holds from its sample table.
#pragma once

#include <string>

#include "pipeline/status.h"

namespace sp {

// Zeroes the creation and modification times of every mvhd, tkhd and mdhd box in the MP4
// bytes, in place. Returns the number of boxes changed, or a failure when the box structure
// is malformed (a size running past the end).
StatusOr<int> clearMp4Times(std::string& bytes);

// The number of samples (frames) of the first video track ('vide' handler) in the MP4 bytes,
// from its stsz or stz2 box; a failure when the boxes are malformed or there is no such track.
StatusOr<long> mp4VideoSamples(const std::string& bytes);

}  // namespace sp
