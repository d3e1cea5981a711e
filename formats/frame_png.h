// The render stage's frame images (frames/00001.png): 8-bit RGB PNGs, non-interlaced, one
// IDAT. Every row Up-filtered (measured smaller and faster than libpng's adaptive filters on
// the cloth weave), deflated at the scene's png_compression: level 1, the default, with ISA-L's
// igzip (2.3x libdeflate's speed on the bridge's frames for 5 % more bytes: issue 18), the
// other levels with libdeflate.
// Read back with libdeflate too (the encode stage): any 8-bit RGB, non-interlaced PNG, with
// any of PNG's five row filters; other kinds of PNG are refused, for the caller to read another way.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/status.h"
#include "pipeline/written_frames.h"

namespace cv {
class Mat;
}

struct libdeflate_compressor;
struct libdeflate_decompressor;

namespace sp {

// Rows of 8-bit RGB pixels: `top` is the first byte of the top row, `stride` the bytes from
// one row to the one below it (negative for an image stored bottom-up, as GL reads back).
struct RgbRows {
  const unsigned char* top = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;
};

// Which library deflates level 1: igzip (the default, the fastest) or libdeflate (render_bench
// times the two side by side). Every other level is libdeflate's.
enum class LevelOneDeflater { kIgzip, kLibdeflate };

// Encodes frames as PNG; keeps its compressor and scratch rows between frames. One per thread.
class FramePngWriter {
 public:
  // `level` 0..9 (clamped): 0 stores the rows unfiltered and uncompressed.
  explicit FramePngWriter(int level, LevelOneDeflater levelOne = LevelOneDeflater::kIgzip);
  ~FramePngWriter();
  FramePngWriter(const FramePngWriter&) = delete;
  FramePngWriter& operator=(const FramePngWriter&) = delete;

  // The PNG file's bytes for `image`.
  StatusOr<std::string> encode(const RgbRows& image);

 private:
  // Deflates filtered_ into compressed_ (`capacity` bytes) with igzip at level 1; the stream's
  // bytes, or 0 when it did not fit.
  size_t igzipCompress(size_t capacity);

  int level_;
  libdeflate_compressor* compressor_ = nullptr;
  std::vector<unsigned char> igzipLevelBuffer_;  // igzip's level-1 hash tables (level 1 only)
  std::vector<unsigned char> filtered_;    // filter byte + row, per row
  std::vector<unsigned char> compressed_;  // the zlib stream
};

// A frame PNG's size, from its header.
struct FrameSize {
  int width = 0;
  int height = 0;
};

// Decodes frame PNGs; keeps its decompressor and scratch rows between frames. One per thread.
class FramePngReader {
 public:
  FramePngReader();
  ~FramePngReader();
  FramePngReader(const FramePngReader&) = delete;
  FramePngReader& operator=(const FramePngReader&) = delete;

  // The size in `png`'s header; an error for what is not an 8-bit RGB, non-interlaced PNG.
  StatusOr<FrameSize> size(const std::string& png);
  // Decodes `png` into BGR rows (OpenCV's order), top row first at `out`, `stride` bytes
  // apart; `out` holds size(png). Checks every chunk's CRC and the stream's Adler-32.
  Status decodeBgr(const std::string& png, unsigned char* out, std::ptrdiff_t stride);

 private:
  libdeflate_decompressor* decompressor_ = nullptr;
  std::string stream_;                     // the IDAT chunks' data, joined
  std::vector<unsigned char> filtered_;    // filter byte + row, per row
};

// A frame file's bytes as a BGR image: the render stage's PNGs through `reader` (libdeflate),
// any other image through OpenCV. Empty when the bytes are no image.
cv::Mat decodeFrameBgr(const std::string& bytes, FramePngReader& reader);

// `pixels` as a BGR image: what decodeFrameBgr gives for their PNG.
cv::Mat bgrFromPixels(const FramePixels& pixels);

}  // namespace sp
