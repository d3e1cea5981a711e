// The contact sheet: a grid of evenly spaced rendered frames, each labelled, as one PNG.
#pragma once

#include <string>
#include <vector>

#include "pipeline/file_system.h"

namespace sp {

// How the sheet is laid out.
struct ContactSheetLayout {
  int columns = 4;
  int maxFrames = 12;
  int tileWidth = 240;  // px; the height follows the frames' aspect ratio
};

// Indices of up to `count` evenly spaced items of `total`, first and last included.
std::vector<size_t> evenlySpaced(size_t total, size_t count);

// PNG bytes of the sheet made from `frames` (paths under `outDir`), labelled by frame number.
StatusOr<std::string> contactSheetPng(FileSystem& fs, const std::string& outDir,
                                      const std::vector<std::string>& frames, double fps,
                                      const ContactSheetLayout& layout = {});

}  // namespace sp
