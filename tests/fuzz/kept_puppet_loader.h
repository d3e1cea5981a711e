// The fuzz harness's puppet cache: the shipped puppet built once and handed out again while its
// file holds the shipped text, so an input in place of the scene file is not followed by the
// same puppet build every run. Any other text (the input itself, in place of the puppet file)
// or any other puppet path is parsed afresh and not kept. A built puppet depends only on its
// file and the assets it names, and the harness never changes an asset.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/input_limits.h"
#include "stages/parse/puppet_parser.h"

namespace sp::fuzz {

class KeptPuppetLoader : public PuppetLoader {
 public:
  // Keeps the puppet that `text` at `file` builds (built when it is first asked for).
  void keep(const std::string& file, std::string text) { kept_.insert_or_assign(file, Kept{std::move(text), {}, {}}); }

  StatusOr<Puppet> load(FileSystem& fs, const std::string& path, ParseDeps& deps) override {
    auto it = kept_.find(path);
    if (it == kept_.end()) return build(fs, path, deps);
    auto text = fs.readFile(path, kMaxYamlFileBytes);
    if (!text.isOk() || *text != it->second.text) return build(fs, path, deps);
    Kept& kept = it->second;
    if (!kept.puppet) {
      const size_t before = deps.files.size();
      kept.puppet = build(fs, path, deps);
      kept.files.assign(deps.files.begin() + static_cast<long>(before), deps.files.end());
      return *kept.puppet;
    }
    deps.files.insert(deps.files.end(), kept.files.begin(), kept.files.end());
    return *kept.puppet;
  }

  // Puppets built so far (the kept ones once each, and every other).
  int built() const { return built_; }

 private:
  StatusOr<Puppet> build(FileSystem& fs, const std::string& path, ParseDeps& deps) {
    ++built_;
    return parsePuppetFile(fs, path, deps);
  }

  // A kept file's text and, once built, its puppet (or its error) and the files the build read.
  struct Kept {
    std::string text;
    std::optional<StatusOr<Puppet>> puppet;
    std::vector<std::string> files;
  };
  std::map<std::string, Kept> kept_;  // by puppet file path
  int built_ = 0;
};

}  // namespace sp::fuzz
