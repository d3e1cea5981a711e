#include "stages/encode/mp4_times.h"

#include <cstdint>
#include <cstring>

namespace sp {

namespace {

uint64_t readBig(const std::string& b, size_t at, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// Boxes that only hold other boxes, down to the three headers that carry times.
bool isContainer(const char* type) {
  return std::memcmp(type, "moov", 4) == 0 || std::memcmp(type, "trak", 4) == 0 ||
         std::memcmp(type, "mdia", 4) == 0;
}

bool carriesTimes(const char* type) {
  return std::memcmp(type, "mvhd", 4) == 0 || std::memcmp(type, "tkhd", 4) == 0 ||
         std::memcmp(type, "mdhd", 4) == 0;
}

// Walks the boxes in [begin, end); zeroes the times of the headers found.
Status clearIn(std::string& b, size_t begin, size_t end, int& changed) {
  size_t at = begin;
  while (at + 8 <= end) {
    uint64_t size = readBig(b, at, 4);
    size_t header = 8;
    if (size == 1) {  // 64-bit size follows the type
      if (at + 16 > end) return Status::failed("MP4 box at byte " + std::to_string(at) + " is cut short");
      size = readBig(b, at + 8, 8);
      header = 16;
    } else if (size == 0) {  // runs to the end of its parent
      size = end - at;
    }
    if (size < header || size > end - at)
      return Status::failed("MP4 box at byte " + std::to_string(at) + " runs past its parent");
    const char* type = b.data() + at + 4;
    size_t body = at + header;
    if (isContainer(type)) {
      Status s = clearIn(b, body, at + size, changed);
      if (!s.isOk()) return s;
    } else if (carriesTimes(type)) {
      // A full box: version (1 byte) and flags (3); then two times of 4 bytes (version 0) or 8.
      if (size < header + 4) return Status::failed("MP4 header box at byte " + std::to_string(at) + " is empty");
      int width = b[body] == 1 ? 8 : 4;
      if (header + 4 + 2 * width > size)
        return Status::failed("MP4 header box at byte " + std::to_string(at) + " is too short");
      std::memset(&b[body + 4], 0, 2 * width);
      ++changed;
    }
    at += size;
  }
  return Status::ok();
}

// Calls visit(type, body, end) for each box in [begin, end); stops at a failure or when visit
// returns false.
template <typename Visit>
Status forEachBox(const std::string& b, size_t begin, size_t end, Visit visit) {
  size_t at = begin;
  while (at + 8 <= end) {
    uint64_t size = readBig(b, at, 4);
    size_t header = 8;
    if (size == 1) {
      if (at + 16 > end) return Status::failed("MP4 box at byte " + std::to_string(at) + " is cut short");
      size = readBig(b, at + 8, 8);
      header = 16;
    } else if (size == 0) {
      size = end - at;
    }
    if (size < header || size > end - at)
      return Status::failed("MP4 box at byte " + std::to_string(at) + " runs past its parent");
    auto more = visit(b.data() + at + 4, at + header, at + size);
    if (!more.isOk()) return more.status();
    if (!*more) return Status::ok();
    at += size;
  }
  return Status::ok();
}

// What one trak box says: whether it is video, and its sample count (-1: no table seen).
struct TrackSamples {
  bool video = false;
  long samples = -1;
};

Status scanTrack(const std::string& b, size_t begin, size_t end, TrackSamples& track) {
  return forEachBox(b, begin, end, [&](const char* type, size_t body, size_t boxEnd) -> StatusOr<bool> {
    if (std::memcmp(type, "mdia", 4) == 0 || std::memcmp(type, "minf", 4) == 0 || std::memcmp(type, "stbl", 4) == 0) {
      Status s = scanTrack(b, body, boxEnd, track);
      if (!s.isOk()) return s;
    } else if (std::memcmp(type, "hdlr", 4) == 0) {  // version+flags, pre_defined, handler type
      if (boxEnd - body < 12) return Status::failed("MP4 hdlr box at byte " + std::to_string(body) + " is too short");
      track.video = std::memcmp(b.data() + body + 8, "vide", 4) == 0;
    } else if (std::memcmp(type, "stsz", 4) == 0 || std::memcmp(type, "stz2", 4) == 0) {
      // stsz: version+flags, sample size, count; stz2: version+flags, reserved+field size, count.
      if (boxEnd - body < 12) return Status::failed("MP4 sample size box at byte " + std::to_string(body) + " is too short");
      track.samples = static_cast<long>(readBig(b, body + 8, 4));
    }
    return true;
  });
}

}  // namespace

StatusOr<long> mp4VideoSamples(const std::string& bytes) {
  long samples = -1;
  Status s = forEachBox(bytes, 0, bytes.size(), [&](const char* type, size_t body, size_t end) -> StatusOr<bool> {
    if (std::memcmp(type, "moov", 4) != 0) return true;
    Status inMoov = forEachBox(bytes, body, end, [&](const char* inner, size_t trakBody, size_t trakEnd) -> StatusOr<bool> {
      if (std::memcmp(inner, "trak", 4) != 0) return true;
      TrackSamples track;
      Status t = scanTrack(bytes, trakBody, trakEnd, track);
      if (!t.isOk()) return t;
      if (track.video && track.samples >= 0) samples = track.samples;
      return samples < 0;  // the first video track
    });
    if (!inMoov.isOk()) return inMoov;
    return false;
  });
  if (!s.isOk()) return s;
  if (samples < 0) return Status::failed("the MP4 has no video track with a sample table");
  return samples;
}

StatusOr<int> clearMp4Times(std::string& bytes) {
  int changed = 0;
  Status s = clearIn(bytes, 0, bytes.size(), changed);
  if (!s.isOk()) return s;
  return changed;
}

}  // namespace sp
