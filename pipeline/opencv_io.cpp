#include "pipeline/opencv_io.h"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "pipeline/opencv_io_table.h"

namespace sp::opencv_io {
namespace {

constexpr const char* kModuleName = "libsp_opencv_io.so";

// Loads the module once: beside the executable, else where this build put it. A module that
// cannot be loaded ends the process with the dynamic loader's own exit code and message, as a
// missing shared library did at start: an exception would be caught by the callers that turn
// OpenCV's exceptions into "not a readable image", blaming the user's file for the install.
const Table& table() {
  static const Table* loaded = [] {
    std::string tried;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    std::vector<std::string> candidates{(exe.parent_path() / kModuleName).string()};
#ifdef SP_OPENCV_IO_MODULE
    candidates.push_back(SP_OPENCV_IO_MODULE);
#endif
    for (const std::string& path : candidates) {
      void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) {
        tried += std::string("\n  ") + dlerror();
        continue;
      }
      auto entry = reinterpret_cast<const Table* (*)()>(dlsym(handle, "sp_opencv_io_table"));
      if (entry != nullptr) return entry();
      tried += "\n  " + path + ": no sp_opencv_io_table";
    }
    std::fprintf(stderr, "error while loading shared libraries: cannot load %s, which reads and writes image and "
                 "video files:%s\n", kModuleName, tried.c_str());
    std::_Exit(127);
  }();
  return *loaded;
}

}  // namespace

cv::Mat imdecode(cv::InputArray encoded, int flags) { return table().imdecode(encoded, flags); }

bool imencode(const std::string& extension, cv::InputArray image, std::vector<unsigned char>& encoded,
              const std::vector<int>& params) {
  return table().imencode(extension, image, encoded, params);
}

bool imwrite(const std::string& path, cv::InputArray image, const std::vector<int>& params) {
  return table().imwrite(path, image, params);
}

std::unique_ptr<VideoWriter> openVideoWriter(const std::string& target, int apiPreference, int fourcc, double fps,
                                             const cv::Size& size, bool isColor) {
  return table().openVideoWriter(target, apiPreference, fourcc, fps, size, isColor);
}

int countFramesByDecoding(const std::string& path, int apiPreference) {
  return table().countFramesByDecoding(path, apiPreference);
}

}  // namespace sp::opencv_io
