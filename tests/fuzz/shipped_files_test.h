// The fixture the fuzz harness's cache tests share: the shipped scene and puppet files in a fake
// file system, parsed with one of them replaced, fresh or through the cache under test.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "../test_support.h"
#include "tests/fuzz/caching_asset_decoder.h"
#include "tests/fuzz/shipped_files.h"

namespace sp::fuzz {

class ShippedFilesTest : public ::testing::Test {
 protected:
  void SetUp() override { addShippedFiles(sp::testing::sourceDir(), fs); }

  // Hands the cache under test to a parse (called for the parses through it).
  virtual void useCache(ParseDeps& deps) = 0;

  // The parse of the terrain scene with `file` holding `text` (the shipped files otherwise):
  // scene.json, or the error, then the files the parse recorded; through the cache under test
  // when `throughCache`.
  std::string parse(const std::string& file, const std::string& text, bool throughCache) {
    std::string original = fs.files[file];
    fs.files[file] = text;
    ParseDeps deps;
    deps.decoder = &decoded;
    if (throughCache) useCache(deps);
    auto scene = parseSceneFile(fs, kScene, deps);
    fs.files[file] = original;
    std::string files;
    for (auto& f : deps.files) files += f + "\n";
    return (scene.isOk() ? sceneToJson(*scene) : "error: " + scene.status().message()) + "\nfiles:\n" + files;
  }

  // `text` with its first `from` replaced by `to` (a failed expectation when there is none).
  static std::string edited(std::string text, const std::string& from, const std::string& to) {
    auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  }

  static constexpr const char* kScene = "scenes/terrain.yaml";
  static constexpr const char* kPuppet = "puppets/scholar/puppet.yaml";
  FakeFileSystem fs;
  DirectAssetDecoder direct;
  CachingAssetDecoder decoded{direct};
};

}  // namespace sp::fuzz
