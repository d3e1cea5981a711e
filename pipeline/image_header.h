// An image's size read from its header alone, so a decompression bomb is refused before decoding.
#pragma once

#include <cstdint>
#include <string>

#include "pipeline/status.h"

namespace sp {

// The image formats the program decodes: those whose size a header reader tells before decoding.
enum class ImageKind { kUnknown, kPng, kJpeg };

// Which kind of image `bytes` holds, by its signature.
ImageKind imageKind(const std::string& bytes);

// Width and height of a PNG from its header (libpng reads nothing more); false when the bytes
// are not a PNG.
bool pngSize(const std::string& bytes, std::uint64_t& width, std::uint64_t& height);
// Width and height of a JPEG from its frame header (libjpeg's jpeg_read_header); false when the
// bytes are not a readable JPEG header.
bool jpegSize(const std::string& bytes, std::uint64_t& width, std::uint64_t& height);
// Ok when the bytes are a PNG or JPEG of at most kMaxImagePixels; otherwise a message that starts
// with `what` ("texture file 'a.png'"). Other formats are refused before any decoder sees them,
// because their size cannot be bounded first.
Status checkImagePixels(const std::string& bytes, const std::string& what);

}  // namespace sp
