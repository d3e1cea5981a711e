#include "pipeline/image_header.h"

#include <csetjmp>
#include <cstdio>

#include <jpeglib.h>
#include <png.h>

#include "pipeline/input_limits.h"

namespace sp {

namespace {

// libjpeg reports errors through a callback that must not return; this one jumps back.
struct JpegErrorJump {
  jpeg_error_mgr manager;
  std::jmp_buf back;
};

void jumpBackOnJpegError(j_common_ptr info) { std::longjmp(reinterpret_cast<JpegErrorJump*>(info->err)->back, 1); }
void ignoreJpegMessage(j_common_ptr) {}

}  // namespace

ImageKind imageKind(const std::string& bytes) {
  // The first four bytes of the signature: a PNG damaged after them is still called a PNG (and
  // then refused by its decoder as unreadable).
  if (bytes.size() >= 4 && png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 4) == 0)
    return ImageKind::kPng;
  if (bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF && static_cast<unsigned char>(bytes[1]) == 0xD8 &&
      static_cast<unsigned char>(bytes[2]) == 0xFF)
    return ImageKind::kJpeg;
  return ImageKind::kUnknown;
}

bool pngSize(const std::string& bytes, std::uint64_t& width, std::uint64_t& height) {
  if (imageKind(bytes) != ImageKind::kPng) return false;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return false;
  width = image.width;
  height = image.height;
  png_image_free(&image);
  return true;
}

bool jpegSize(const std::string& bytes, std::uint64_t& width, std::uint64_t& height) {
  if (imageKind(bytes) != ImageKind::kJpeg) return false;
  jpeg_decompress_struct info{};
  JpegErrorJump error{};
  info.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = jumpBackOnJpegError;
  error.manager.output_message = ignoreJpegMessage;
  if (setjmp(error.back)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  if (jpeg_read_header(&info, TRUE) != JPEG_HEADER_OK) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  width = info.image_width;
  height = info.image_height;
  jpeg_destroy_decompress(&info);
  return true;
}

Status checkImagePixels(const std::string& bytes, const std::string& what) {
  std::uint64_t width = 0, height = 0;
  switch (imageKind(bytes)) {
    case ImageKind::kPng:
      if (!pngSize(bytes, width, height)) return Status::ok();  // a damaged header: the decoder says so
      break;
    case ImageKind::kJpeg:
      if (!jpegSize(bytes, width, height)) return Status::ok();
      break;
    case ImageKind::kUnknown:
      return Status::badInput(what + " is not a PNG or JPEG image (the formats whose size is read before decoding)");
  }
  if (width * height <= kMaxImagePixels) return Status::ok();
  return Status::badInput(what + " is " + std::to_string(width) + " x " + std::to_string(height) +
                          " pixels; the limit is " + std::to_string(kMaxImagePixels / 1'000'000) +
                          " million pixels (see docs/scene-format.md, Limits)");
}

}  // namespace sp
