// Helpers shared by the stage tests: the source folder, fresh temp folders, whole files and
// the shipped scenes, parsed.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "pipeline/file_system.h"
#include "stages/parse/scene_parser.h"

namespace sp::testing {

// The repository root (set by CMake for each test executable).
inline std::string sourceDir() { return SHADOWPLAY_SOURCE_DIR; }

// A fresh, empty temp folder.
inline std::string makeTempDir() {
  char pattern[] = "/tmp/sp-test-XXXXXX";
  return mkdtemp(pattern);
}

// A file's whole contents ("" when it cannot be read).
inline std::string readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// A shipped scene (scenes/<name>.yaml), parsed; aborts the test program if it does not parse.
inline Scene shippedScene(const std::string& name) {
  RealFileSystem fs;
  ParseDeps deps;
  auto scene = parseSceneFile(fs, sourceDir() + "/scenes/" + name + ".yaml", deps);
  if (!scene.isOk()) std::abort();
  return *scene;
}

}  // namespace sp::testing
