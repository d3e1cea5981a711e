// libFuzzer target for the scene and puppet parsers. The first byte picks which file the rest
// of the input becomes: even -> the terrain scene, parsed with the shipped puppet; odd -> the
// puppet file, parsed through the least scene that checks a puppet (tests/fuzz/puppet-stage.yaml,
// so that these inputs do not re-check the terrain's scenery every run). The shipped
// puppet's and scenes' files are loaded once into a fake file
// system, so every run parses from memory; the input replaces its file there for the one run.
// What the parse decodes (meshes, textures, traced images, audio) is kept by path and content
// (caching_asset_decoder.h), so the shipped assets are decoded once, not on every input, and
// the YAML tree of the one of the two files that the input did not replace is parsed once
// (kept_yaml_loader.h), and so is the shipped puppet built once (kept_puppet_loader.h); the
// file the input replaced is parsed and checked in full every run.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "stages/parse/scene_parser.h"
#include "tests/fuzz/caching_asset_decoder.h"
#include "tests/fuzz/kept_puppet_loader.h"
#include "tests/fuzz/kept_yaml_loader.h"
#include "tests/fuzz/shipped_files.h"

namespace {

// Where the puppet inputs' scene lies in the fake file system (its puppet: ../puppets/...).
constexpr const char* kPuppetStage = "fuzz/puppet-stage.yaml";

sp::FakeFileSystem& baseFiles() {
  static sp::FakeFileSystem* fs = [] {
    auto* f = new sp::FakeFileSystem;
    const char* root = std::getenv("SHADOWPLAY_SOURCE_DIR");
    const std::string dir = root ? root : ".";
    sp::fuzz::addShippedFiles(dir, *f);
    sp::RealFileSystem real;
    f->files[kPuppetStage] = *real.readFile(dir + "/tests/fuzz/puppet-stage.yaml");
    return f;
  }();
  return *fs;
}

sp::AssetDecoder& assets() {
  static sp::DirectAssetDecoder* direct = new sp::DirectAssetDecoder;
  static sp::fuzz::CachingAssetDecoder* cache = new sp::fuzz::CachingAssetDecoder(*direct);
  return *cache;
}

sp::YamlLoader& yamlTrees() {
  static sp::fuzz::KeptYamlLoader* kept = [] {
    auto* k = new sp::fuzz::KeptYamlLoader;
    for (auto& [path, text] : baseFiles().files)
      if (path.size() > 5 && path.compare(path.size() - 5, 5, ".yaml") == 0) k->keep(path, text);
    return k;
  }();
  return *kept;
}

sp::PuppetLoader& puppets() {
  static sp::fuzz::KeptPuppetLoader* kept = [] {
    auto* k = new sp::fuzz::KeptPuppetLoader;
    k->keep("puppets/scholar/puppet.yaml", baseFiles().files.at("puppets/scholar/puppet.yaml"));
    return k;
  }();
  return *kept;
}

}  // namespace

// AddressSanitizer's settings for this target (ASAN_OPTIONS, when set, goes on top of them): a
// 16 MB quarantine instead of 256 MB. A use after free is still caught while the freed block has
// not been handed out again, i.e. within about a hundred inputs' allocations (an input allocates
// well under 1 MB); the default's quarantine is never recycled in a short run, so every
// allocation touched fresh pages, and the inputs ran 1.6 times slower (replayed side by side).
extern "C" const char* __asan_default_options() { return "quarantine_size_mb=16"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  sp::FakeFileSystem& fs = baseFiles();
  const bool sceneInput = data[0] % 2 == 0;
  const std::string file = sceneInput ? "scenes/terrain.yaml" : "puppets/scholar/puppet.yaml";
  std::string& slot = fs.files[file];
  std::string original = std::move(slot);
  slot.assign(reinterpret_cast<const char*>(data + 1), size - 1);
  sp::ParseDeps deps;
  deps.decoder = &assets();
  deps.yaml = &yamlTrees();
  deps.puppets = &puppets();
  auto scene = sp::parseSceneFile(fs, sceneInput ? "scenes/terrain.yaml" : kPuppetStage, deps);
  fs.files[file] = std::move(original);
  if (!scene.isOk() && scene.status().code() != sp::StatusCode::kBadInput) __builtin_trap();
  return 0;
}
