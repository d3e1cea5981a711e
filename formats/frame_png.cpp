#include "formats/frame_png.h"

#include <isa-l/igzip_lib.h>
#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "pipeline/opencv_io.h"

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

FramePngWriter::FramePngWriter(int level, LevelOneDeflater levelOne) : level_(std::clamp(level, 0, 9)) {
  compressor_ = libdeflate_alloc_compressor(level_);
  if (level_ == 1 && levelOne == LevelOneDeflater::kIgzip) igzipLevelBuffer_.resize(ISAL_DEF_LVL1_DEFAULT);
}

size_t FramePngWriter::igzipCompress(size_t capacity) {
  isal_zstream stream;
  isal_deflate_stateless_init(&stream);
  stream.level = 1;
  stream.level_buf = igzipLevelBuffer_.data();
  stream.level_buf_size = static_cast<std::uint32_t>(igzipLevelBuffer_.size());
  stream.gzip_flag = IGZIP_ZLIB;
  stream.end_of_stream = 1;
  stream.flush = NO_FLUSH;
  stream.next_in = filtered_.data();
  stream.avail_in = static_cast<std::uint32_t>(filtered_.size());
  stream.next_out = compressed_.data();
  stream.avail_out = static_cast<std::uint32_t>(capacity);
  if (isal_deflate_stateless(&stream) != COMP_OK) return 0;
  return stream.total_out;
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
  // Room for either compressor's worst case (stored blocks: 5 bytes per 64 KB, plus the zlib
  // header and trailer).
  compressed_.resize(libdeflate_zlib_compress_bound(compressor_, filtered_.size()) + filtered_.size() / 1024 + 64);
  size_t streamBytes = 0;
  if (!igzipLevelBuffer_.empty() && filtered_.size() <= std::numeric_limits<std::uint32_t>::max() / 2)
    streamBytes = igzipCompress(compressed_.size());
  if (streamBytes == 0)
    streamBytes = libdeflate_zlib_compress(compressor_, filtered_.data(), filtered_.size(), compressed_.data(),
                                           compressed_.size());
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

namespace {

std::uint32_t readBigEndian(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// PNG's Paeth predictor: of left, above and upper-left, the one nearest left + above - upper-left.
inline unsigned char paeth(int a, int b, int c) {
  int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<unsigned char>(pa <= pb && pa <= pc ? a : (pb <= pc ? b : c));
}

// One chunk of a PNG: its type and data. Walks the file; checks each CRC.
struct PngChunks {
  const std::string& png;
  size_t at = 8;
  Status next(std::string& type, const unsigned char*& data, size_t& size) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(png.data());
    if (png.size() - at < 12) return Status::ioError("PNG: cut short before its IEND chunk");
    size = readBigEndian(bytes + at);
    if (size > png.size() - at - 12) return Status::ioError("PNG: a chunk runs past the end of the file");
    type.assign(png, at + 4, 4);
    data = bytes + at + 8;
    std::uint32_t crc = libdeflate_crc32(0, bytes + at + 4, 4 + size);
    if (crc != readBigEndian(bytes + at + 8 + size)) return Status::ioError("PNG: the " + type + " chunk's CRC is wrong");
    at += 12 + size;
    return Status::ok();
  }
};

}  // namespace

FramePngReader::FramePngReader() { decompressor_ = libdeflate_alloc_decompressor(); }
FramePngReader::~FramePngReader() { libdeflate_free_decompressor(decompressor_); }

StatusOr<FrameSize> FramePngReader::size(const std::string& png) {
  if (png.size() < 8 + 25 || std::memcmp(png.data(), kPngSignature, sizeof kPngSignature) != 0)
    return Status::ioError("not a PNG file");
  const auto* ihdr = reinterpret_cast<const unsigned char*>(png.data()) + 8;
  if (readBigEndian(ihdr) != 13 || std::memcmp(ihdr + 4, "IHDR", 4) != 0) return Status::ioError("PNG: no IHDR first");
  const unsigned char* h = ihdr + 8;
  std::uint32_t width = readBigEndian(h), height = readBigEndian(h + 4);
  if (h[8] != 8 || h[9] != 2 || h[10] != 0 || h[11] != 0 || h[12] != 0)
    return Status::ioError("PNG: not 8-bit RGB, non-interlaced");
  // Deflate packs at most 1032 bytes into one, so a header claiming more rows than the file
  // could hold is damaged: refused before anything that size is allocated.
  const double rawBytes = (1.0 + 3.0 * width) * height;
  if (width == 0 || height == 0 || width > (1u << 14) || height > (1u << 14) ||
      rawBytes > 1032.0 * static_cast<double>(png.size()) + 4096.0)
    return Status::ioError("PNG: a size of " + std::to_string(width) + " x " + std::to_string(height) +
                           " that the file cannot hold");
  return FrameSize{static_cast<int>(width), static_cast<int>(height)};
}

Status FramePngReader::decodeBgr(const std::string& png, unsigned char* out, std::ptrdiff_t stride) {
  if (!decompressor_) return Status::failed("PNG: out of memory for the decompressor");
  auto frameSize = size(png);
  if (!frameSize.isOk()) return frameSize.status();
  stream_.clear();
  PngChunks chunks{png};
  for (bool first = true;; first = false) {
    std::string type;
    const unsigned char* data = nullptr;
    size_t length = 0;
    SP_RETURN_IF_ERROR(chunks.next(type, data, length));
    if (type == "IEND") break;
    if (type == "IDAT") {
      stream_.append(reinterpret_cast<const char*>(data), length);
    } else if (!first && (type[0] & 0x20) == 0) {
      return Status::ioError("PNG: an unknown critical chunk " + type);  // PLTE has no place in RGB
    }
  }
  const size_t width = static_cast<size_t>(frameSize->width), height = static_cast<size_t>(frameSize->height);
  const size_t rowBytes = 3 * width, lineBytes = 1 + rowBytes;
  filtered_.resize(lineBytes * height);
  size_t got = 0;
  if (libdeflate_zlib_decompress(decompressor_, stream_.data(), stream_.size(), filtered_.data(), filtered_.size(),
                                 &got) != LIBDEFLATE_SUCCESS ||
      got != filtered_.size())
    return Status::ioError("PNG: the image data is damaged or of the wrong size");
  // Undoes each row's filter straight into BGR: every predictor uses the same channel of the
  // pixel to the left and above, so writing channel c at 2 - c leaves them where they were.
  for (size_t y = 0; y < height; ++y) {
    const unsigned char* line = filtered_.data() + y * lineBytes;
    const unsigned char filter = line[0];
    const unsigned char* in = line + 1;
    unsigned char* row = out + static_cast<std::ptrdiff_t>(y) * stride;
    const unsigned char* above = y > 0 ? row - stride : nullptr;
    if (filter > 4) return Status::ioError("PNG: row " + std::to_string(y) + " has an unknown filter " + std::to_string(filter));
    if (filter == 0 || (filter == 2 && !above)) {  // None, or Up on the top row (above is zeros)
      for (size_t x = 0; x < rowBytes; x += 3) {
        row[x] = in[x + 2];
        row[x + 1] = in[x + 1];
        row[x + 2] = in[x];
      }
      continue;
    }
    if (filter == 2) {  // Up: what the render stage writes
      for (size_t x = 0; x < rowBytes; x += 3) {
        row[x] = static_cast<unsigned char>(in[x + 2] + above[x]);
        row[x + 1] = static_cast<unsigned char>(in[x + 1] + above[x + 1]);
        row[x + 2] = static_cast<unsigned char>(in[x] + above[x + 2]);
      }
      continue;
    }
    for (size_t x = 0; x < rowBytes; x += 3) {
      for (size_t c = 0; c < 3; ++c) {
        const size_t o = x + 2 - c;  // where channel c goes in BGR
        const int left = x >= 3 ? row[o - 3] : 0;
        const int up = above ? above[o] : 0;
        const int upLeft = above && x >= 3 ? above[o - 3] : 0;
        int predicted = 0;
        switch (filter) {
          case 1: predicted = left; break;
          case 2: predicted = up; break;
          case 3: predicted = (left + up) >> 1; break;
          case 4: predicted = paeth(left, up, upLeft); break;
          default: break;
        }
        row[o] = static_cast<unsigned char>(in[x + c] + predicted);
      }
    }
  }
  return Status::ok();
}

cv::Mat decodeFrameBgr(const std::string& bytes, FramePngReader& reader) {
  auto size = reader.size(bytes);
  if (size.isOk()) {
    cv::Mat frame(size->height, size->width, CV_8UC3);
    if (reader.decodeBgr(bytes, frame.data, static_cast<std::ptrdiff_t>(frame.step)).isOk()) return frame;
  }
  try {
    return opencv_io::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data())),
                               cv::IMREAD_COLOR);
  } catch (const std::exception&) {
    return cv::Mat();
  }
}

cv::Mat bgrFromPixels(const FramePixels& pixels) {
  const size_t n = static_cast<size_t>(pixels.width) * static_cast<size_t>(pixels.height);
  if (n == 0 || pixels.rgb.size() != 3 * n) return cv::Mat();
  cv::Mat bgr(pixels.height, pixels.width, CV_8UC3);
  const unsigned char* in = pixels.rgb.data();
  unsigned char* out = bgr.data;  // continuous: rows packed like `pixels`
  for (size_t i = 0; i < 3 * n; i += 3) {
    out[i] = in[i + 2];
    out[i + 1] = in[i + 1];
    out[i + 2] = in[i];
  }
  return bgr;
}

}  // namespace sp
