// The fuzz harness's YAML cache: the trees of the shipped scene and puppet files, each parsed
// once. A file that holds a kept file's text (the one of the two files the input did not
// replace) gets the kept tree; any other text (the input itself) is parsed afresh and not kept.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "stages/parse/yaml_reader.h"

namespace sp::fuzz {

class KeptYamlLoader : public YamlLoader {
 public:
  // Keeps the tree of `text` for the file named `file` (parsed when it is first asked for).
  void keep(const std::string& file, std::string text) { kept_.insert_or_assign(file, Kept{std::move(text), {}}); }

  StatusOr<YAML::Node> load(const YamlSource& source) override {
    auto it = kept_.find(source.file);
    if (it == kept_.end() || it->second.text != source.text) {
      ++parsed_;
      return source.load();
    }
    if (!it->second.tree) {
      ++parsed_;
      it->second.tree = source.load();
    }
    return *it->second.tree;
  }

  // Texts parsed so far (the kept ones once each, and every other).
  int parsed() const { return parsed_; }

 private:
  // A kept file's text and, once parsed, its tree (or its error).
  struct Kept {
    std::string text;
    std::optional<StatusOr<YAML::Node>> tree;
  };
  std::map<std::string, Kept> kept_;  // by file name
  int parsed_ = 0;
};

}  // namespace sp::fuzz
