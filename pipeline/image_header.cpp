#include "pipeline/image_header.h"

#include <png.h>

#include "pipeline/input_limits.h"

namespace sp {

bool pngSize(const std::string& bytes, std::uint64_t& width, std::uint64_t& height) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0) return false;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return false;
  width = image.width;
  height = image.height;
  png_image_free(&image);
  return true;
}

Status checkImagePixels(const std::string& bytes, const std::string& what) {
  std::uint64_t width = 0, height = 0;
  if (!pngSize(bytes, width, height) || width * height <= kMaxImagePixels) return Status::ok();
  return Status::badInput(what + " is " + std::to_string(width) + " x " + std::to_string(height) +
                          " pixels; the limit is " + std::to_string(kMaxImagePixels / 1'000'000) +
                          " million pixels (see docs/scene-format.md, Limits)");
}

}  // namespace sp
