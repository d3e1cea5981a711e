// An image's size read from its header alone, so a decompression bomb is refused before decoding.
#pragma once

#include <cstdint>
#include <string>

#include "pipeline/status.h"

namespace sp {

// Width and height of a PNG from its header (libpng reads nothing more); false when the bytes
// are not a PNG.
bool pngSize(const std::string& bytes, std::uint64_t& width, std::uint64_t& height);
// Ok unless the bytes are a PNG of more than kMaxImagePixels; `what` names the file in the
// message ("texture file 'a.png'").
Status checkImagePixels(const std::string& bytes, const std::string& what);

}  // namespace sp
