#include "formats/frame_png.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace sp {

namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr unsigned char kFilterNone = 0, kFilterUp = 2;  // PNG filter types

void appendBigEndian(std::string& out, std::uint32_t v) {
  const char bytes[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                         static_cast<char>(v)};
  out.append(bytes, 4);
}

// Appends a chunk: length, type, data, CRC-32 of type and data.
void appendChunk(std::string& out, const char type[4], const unsigned char* data, size_t size) {
  appendBigEndian(out, static_cast<std::uint32_t>(size));
  size_t typeAt = out.size();
  out.append(type, 4);
  if (size) out.append(reinterpret_cast<const char*>(data), size);
  std::uint32_t crc = libdeflate_crc32(0, out.data() + typeAt, 4 + size);
  appendBigEndian(out, crc);
}

}  // namespace

FramePngWriter::FramePngWriter(int level) : level_(std::clamp(level, 0, 9)) {
  compressor_ = libdeflate_alloc_compressor(level_);
}

FramePngWriter::~FramePngWriter() { libdeflate_free_compressor(compressor_); }

StatusOr<std::string> FramePngWriter::encode(const RgbRows& image) {
  if (!compressor_) return Status::failed("PNG: out of memory for the compressor");
  if (image.width <= 0 || image.height <= 0 || !image.top) return Status::failed("PNG: an empty image");
  const size_t rowBytes = 3 * static_cast<size_t>(image.width);
  const size_t lineBytes = 1 + rowBytes;
  const size_t height = static_cast<size_t>(image.height);
  filtered_.resize(lineBytes * height);
  const unsigned char filter = level_ == 0 ? kFilterNone : kFilterUp;
  for (size_t y = 0; y < height; ++y) {
    const unsigned char* row = image.top + static_cast<std::ptrdiff_t>(y) * image.stride;
    unsigned char* line = filtered_.data() + y * lineBytes;
    line[0] = filter;
    if (filter == kFilterNone || y == 0) {
      std::memcpy(line + 1, row, rowBytes);  // Up on the top row subtracts zeros
    } else {
      const unsigned char* above = row - image.stride;
      for (size_t x = 0; x < rowBytes; ++x) line[1 + x] = static_cast<unsigned char>(row[x] - above[x]);
    }
  }
  compressed_.resize(libdeflate_zlib_compress_bound(compressor_, filtered_.size()));
  size_t streamBytes =
      libdeflate_zlib_compress(compressor_, filtered_.data(), filtered_.size(), compressed_.data(), compressed_.size());
  if (streamBytes == 0) return Status::internal("PNG: the deflate stream did not fit its bound");

  unsigned char header[13];
  const std::uint32_t w = static_cast<std::uint32_t>(image.width), h = static_cast<std::uint32_t>(image.height);
  for (int i = 0; i < 4; ++i) {
    header[i] = static_cast<unsigned char>(w >> (24 - 8 * i));
    header[4 + i] = static_cast<unsigned char>(h >> (24 - 8 * i));
  }
  header[8] = 8;   // bits per sample
  header[9] = 2;   // colour type: RGB
  header[10] = 0;  // deflate
  header[11] = 0;  // adaptive filtering (one filter type per row)
  header[12] = 0;  // not interlaced
  std::string png;
  png.reserve(8 + 25 + 12 + streamBytes + 12);
  png.append(reinterpret_cast<const char*>(kPngSignature), sizeof kPngSignature);
  appendChunk(png, "IHDR", header, sizeof header);
  appendChunk(png, "IDAT", compressed_.data(), streamBytes);
  appendChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace sp
