// YamlMap: typed, checked access to one YAML mapping, with file:line:col errors and
// "did you mean" for unknown keys. The parser reads every scene and puppet key through it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/diagnostic.h"
#include "pipeline/status.h"

namespace sp {

// A YAML file being read: its path and text, for diagnostics.
struct YamlSource {
  std::string file;
  std::string text;

  // Location of a node (yaml-cpp counts from 0, we count from 1).
  SourceLocation locate(const YAML::Node& node) const;
  // A bad-input Status pointing at `node`.
  Status error(const YAML::Node& node, const std::string& message) const;
  // Parses the text; malformed YAML becomes a located error.
  StatusOr<YAML::Node> load() const;
};

// Turns a YAML file's text into its tree. The parser loads every scene and puppet file through
// one (ParseDeps::yaml), so that a caller that parses the same files over and over (the fuzz
// harness) can keep the trees of the files that did not change.
class YamlLoader {
 public:
  virtual ~YamlLoader() = default;
  // What source.load() answers. The parser only reads a tree, so a kept one can be handed out
  // again.
  virtual StatusOr<YAML::Node> load(const YamlSource& source) = 0;
};

// Inclusive numeric range with a unit for messages ("m", "deg", "").
struct Range {
  double min = -1e300;
  double max = 1e300;
  std::string unit;
  bool minExclusive = false;
};

// One mapping. Construction checks it is a map and that every key is known.
class YamlMap {
 public:
  YamlMap(const YAML::Node& node, const YamlSource& source, std::string path,
          std::vector<std::string> knownKeys);

  // Not ok when the node is not a mapping or holds an unknown key.
  const Status& status() const { return status_; }
  bool has(const std::string& key) const;
  // The node under key (undefined when absent).
  YAML::Node node(const std::string& key) const;
  const YAML::Node& self() const { return node_; }
  // "screen.fps"-style name of a key, for messages.
  std::string pathOf(const std::string& key) const;
  const YamlSource& source() const { return source_; }

  // Required when `fallback` is empty.
  Status number(const std::string& key, double& out, const Range& range,
                std::optional<double> fallback = std::nullopt) const;
  Status integer(const std::string& key, long& out, const Range& range,
                 std::optional<long> fallback = std::nullopt) const;
  Status string(const std::string& key, std::string& out,
                std::optional<std::string> fallback = std::nullopt) const;
  Status boolean(const std::string& key, bool& out, std::optional<bool> fallback = std::nullopt) const;
  // A two-number list [a, b].
  Status vec2(const std::string& key, Eigen::Vector2d& out, const Range& range,
              std::optional<Eigen::Vector2d> fallback = std::nullopt) const;
  // One of a fixed set of words.
  Status choice(const std::string& key, std::string& out, const std::vector<std::string>& allowed,
                std::optional<std::string> fallback = std::nullopt) const;
  // A missing-key error pointing at this map.
  Status missing(const std::string& key) const;

 private:
  YAML::Node node_;
  const YamlSource& source_;
  std::string path_;
  std::vector<std::string> known_;
  Status status_;
  // The map's keys and values in file order, when every key is a text (else lookups go through
  // yaml-cpp, whose node[key] turns each key of the map into a string again on every lookup).
  std::vector<std::pair<std::string, YAML::Node>> entries_;
  bool indexed_ = false;
};

// Reads a scalar node as a finite number; `what` names it in messages.
Status readNumber(const YAML::Node& node, const YamlSource& source, const std::string& what,
                  const Range& range, double& out);
// Reads [x, y].
Status readVec2(const YAML::Node& node, const YamlSource& source, const std::string& what,
                const Range& range, Eigen::Vector2d& out);
// Reads a polygon [[x, y], [x, y], [x, y], ...] with at least three corners and some area.
Status readPolygon(const YAML::Node& node, const YamlSource& source, const std::string& what,
                   std::vector<Eigen::Vector2d>& out);

}  // namespace sp
