// libFuzzer target for the scene and puppet parsers. The first byte picks which file the rest
// of the input becomes: even -> the scene file, odd -> the puppet file (the other one is the
// shipped original). The shipped puppet's meshes and textures are loaded once into a fake
// file system, so every run parses from memory.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "stages/parse/scene_parser.h"

namespace {

sp::FakeFileSystem& baseFiles() {
  static sp::FakeFileSystem* fs = [] {
    auto* f = new sp::FakeFileSystem;
    sp::RealFileSystem real;
    const char* root = std::getenv("SHADOWPLAY_SOURCE_DIR");
    std::string dir = root ? root : ".";
    for (auto* sub : {"puppets/scholar", "scenes"})
      for (auto& entry : std::filesystem::recursive_directory_iterator(dir + "/" + sub))
        if (entry.is_regular_file()) {
          std::string relative = std::filesystem::relative(entry.path(), dir).string();
          f->files[relative] = *real.readFile(entry.path().string());
        }
    return f;
  }();
  return *fs;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  sp::FakeFileSystem fs = baseFiles();
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] % 2 == 0) fs.files["scenes/terrain.yaml"] = text;
  else fs.files["puppets/scholar/puppet.yaml"] = text;
  sp::ParseDeps deps;
  auto scene = sp::parseSceneFile(fs, "scenes/terrain.yaml", deps);
  if (!scene.isOk() && scene.status().code() != sp::StatusCode::kBadInput) __builtin_trap();
  return 0;
}
