// Puts the soundtrack and the captions beside the encoded video in one MP4, with GStreamer:
// the H.264 track is copied as it is (qtdemux -> mp4mux), the sound is encoded as AAC-LC by
// avenc_aac (gstreamer1.0-libav), and the captions become a mov_text (tx3g) subtitle track.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "formats/audio_file.h"
#include "pipeline/scene_model.h"
#include "pipeline/status.h"

namespace sp {

// Samples per channel in one AAC frame; the encoder also puts one frame of priming first.
inline constexpr int kAacFrameSamples = 1024;

// What goes into the film.
struct MuxInput {
  std::string videoPath;               // an MP4 holding one H.264 video track
  double seconds = 0;                  // the video's length
  const DecodedAudio* audio = nullptr; // 48 kHz stereo at least `seconds` long, or null for no sound
  std::string audioTrack;              // instead of `audio`: an MP4 from encodeAacTrack, copied as it is
  std::vector<Caption> captions;       // cues for the subtitle track; empty for none
  int audioBitrate = 160000;           // bits/s
};

// How the mux went.
struct MuxResult {
  std::string audioCodec;    // "aac" (LC) or empty
  std::string audioEncoder;  // "avenc_aac (GStreamer)" or empty
  std::string subtitleCodec; // "mov_text" or empty
  long audioSamplesEncoded = 0;  // per channel, priming excluded; 0 when the sound came encoded (audioTrack)
};

// The samples of `audio` handed to the encoder, [from, to), so that the AAC track lasts the
// video's length to within half an AAC frame. The encoder puts one frame of priming before the
// sound and mp4mux writes no edit list to hide it, so the track is one frame longer than what
// it was given: it gets the mix from its start, cut one frame (and the rounding) short of the
// end, and plays kAacFrameSamples (21.3 ms) behind the picture.
std::pair<long, long> aacSampleSpan(double seconds, long available);

// Encodes `audio` (48 kHz stereo) as AAC-LC into an audio-only MP4 at `outPath`, cut to the
// samples aacSampleSpan(seconds) names, for muxFilm's `audioTrack`: the sound of a film and its
// preview is encoded once, while their video encodes. The file holds no wall-clock time, so
// the film's bytes depend only on its inputs. Returns the samples per channel encoded.
StatusOr<long> encodeAacTrack(const DecodedAudio& audio, double seconds, int bitrate, const std::string& outPath,
                              const std::function<bool()>& stop = nullptr);

// Writes `outPath` (the video, the AAC track and the subtitle track). Fails with GStreamer's
// message when an element is missing or the pipeline stops with an error; `stop()` returning
// true ends it as interrupted.
StatusOr<MuxResult> muxFilm(const MuxInput& input, const std::string& outPath,
                            const std::function<bool()>& stop = nullptr);

// One video-only MP4 and the film it becomes.
struct MuxTarget {
  std::string videoOnly;  // what encodeVideos wrote (a temp name)
  std::string film;       // where the muxed film goes
};

// Muxes each target's video with `input`'s sound and captions into a temp name (all targets
// at once, a thread each), checks that it kept all `frames`, clears its times and, once every
// target has succeeded, renames them into place. Every video-only file and
// temp file is removed however it ends (an interruption in any mux included).
StatusOr<MuxResult> muxInto(const MuxInput& input, const std::vector<MuxTarget>& targets, int frames,
                            const std::function<bool()>& stop = nullptr);

// Whether GStreamer can make every element muxFilm needs: qtdemux, mp4mux and appsrc, and with
// sound avenc_aac, audioconvert and aacparse. The message names the Debian package to install.
Status checkMuxElements(bool withSound);

}  // namespace sp
