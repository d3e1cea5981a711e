// The render stage's index of the film's frames (frames.json) and where each frame lives
// (frames/00001.png ...). Written by render; read by render (its outputs) and by tools.
#pragma once

#include <string>
#include <vector>

#include "pipeline/status.h"

namespace sp {

inline constexpr const char* kFramesIndexJson = "frames.json";

// "frames/00001.png" for index 0.
std::string framePath(long index);

// What frames.json holds.
struct FramesIndex {
  double fps = 0;
  int width = 0, height = 0;
  std::vector<std::string> files;  // relative to the output folder, in film order
};

// Canonical JSON text of the index.
std::string framesIndexJson(const FramesIndex& index);

// Reads the index back.
StatusOr<FramesIndex> framesIndexFromJson(const std::string& text);

}  // namespace sp
