#include "formats/frames_file.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace sp {

std::string framePath(long index) {
  char name[32];
  std::snprintf(name, sizeof name, "frames/%05ld.png", index + 1);
  return name;
}

std::string framesIndexJson(const FramesIndex& index) {
  nlohmann::json j;
  j["fps"] = index.fps;
  j["width"] = index.width;
  j["height"] = index.height;
  j["count"] = index.files.size();
  j["files"] = index.files;
  return j.dump(1) + "\n";
}

StatusOr<FramesIndex> framesIndexFromJson(const std::string& text) {
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("files") || !j["files"].is_array())
    return Status::ioError(std::string(kFramesIndexJson) + " is not a frame index");
  FramesIndex index;
  index.fps = j.value("fps", 0.0);
  index.width = j.value("width", 0);
  index.height = j.value("height", 0);
  for (auto& f : j["files"]) {
    if (!f.is_string()) return Status::ioError(std::string(kFramesIndexJson) + ": a file name is not a string");
    index.files.push_back(f.get<std::string>());
  }
  return index;
}

}  // namespace sp
