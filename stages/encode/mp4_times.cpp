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

}  // namespace

StatusOr<int> clearMp4Times(std::string& bytes) {
  int changed = 0;
  Status s = clearIn(bytes, 0, bytes.size(), changed);
  if (!s.isOk()) return s;
  return changed;
}

}  // namespace sp
