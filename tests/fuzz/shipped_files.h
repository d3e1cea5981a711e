// The files the parse fuzzer and its helpers' tests parse from memory: the scholar puppet's
// folder and the scenes, read from a source tree into a fake file system under their paths
// relative to it ("scenes/terrain.yaml").
#pragma once

#include <filesystem>
#include <string>

#include "pipeline/file_system.h"

namespace sp::fuzz {

inline void addShippedFiles(const std::string& sourceRoot, FakeFileSystem& fs) {
  RealFileSystem real;
  for (auto* sub : {"puppets/scholar", "scenes"})
    for (auto& entry : std::filesystem::recursive_directory_iterator(sourceRoot + "/" + sub))
      if (entry.is_regular_file())
        fs.files[std::filesystem::relative(entry.path(), sourceRoot).string()] = *real.readFile(entry.path().string());
}

}  // namespace sp::fuzz
