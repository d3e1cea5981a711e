#include "stages/parse/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pipeline/input_limits.h"
#include "stages/parse/outline_check.h"

namespace sp {

namespace {

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string describeRange(const Range& r) {
  std::string unit = r.unit.empty() ? "" : " " + r.unit;
  bool hasMin = r.min > -1e299, hasMax = r.max < 1e299;
  if (hasMin && hasMax && r.minExclusive)
    return "greater than " + formatNumber(r.min) + " and at most " + formatNumber(r.max) + unit;
  if (hasMin && hasMax) return "between " + formatNumber(r.min) + " and " + formatNumber(r.max) + unit;
  if (hasMin) return (r.minExclusive ? "greater than " : "at least ") + formatNumber(r.min) + unit;
  if (hasMax) return "at most " + formatNumber(r.max) + unit;
  return "a number";
}

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

SourceLocation YamlSource::locate(const YAML::Node& node) const {
  YAML::Mark mark = node.Mark();
  if (mark.line < 0) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

Status YamlSource::error(const YAML::Node& node, const std::string& message) const {
  return Status::badInput(formatDiagnostic(locate(node), message, text));
}

namespace {

// yaml-cpp recurses once per nesting level and has no limit, so very deep input would
// overflow the stack: refuse it first. Also refuse tabs in indentation, which YAML forbids
// and yaml-cpp reports only as an unclosed map.
Status precheck(const YamlSource& source) {
  constexpr int kMaxDepth = 64;
  int line = 1, column = 0, depth = 0;
  bool atLineStart = true, inComment = false;
  char quote = 0;
  for (char c : source.text) {
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      atLineStart = true;
      inComment = false;
      continue;
    }
    if (atLineStart && c == '\t') {
      SourceLocation where{source.file, line, column};
      return Status::badInput(formatDiagnostic(where, "a tab in the indentation; YAML indents with spaces only",
                                               source.text));
    }
    if (c != ' ') atLineStart = false;
    if (inComment) continue;
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '#') inComment = true;
    else if (c == '"' || c == '\'') quote = c;
    else if (c == '[' || c == '{') ++depth;
    else if ((c == ']' || c == '}') && depth > 0) --depth;
    if (depth > kMaxDepth) {
      SourceLocation where{source.file, line, column};
      return Status::badInput(formatDiagnostic(where, "nesting deeper than 64 levels", source.text));
    }
  }
  // Block nesting: each level needs at least one more column of indentation or one more
  // "- " at the start of a line.
  line = 1;
  size_t start = 0;
  while (start <= source.text.size()) {
    size_t end = source.text.find('\n', start);
    if (end == std::string::npos) end = source.text.size();
    size_t i = start;
    while (i < end && (source.text[i] == ' ' || (source.text[i] == '-' && i + 1 < end && source.text[i + 1] == ' ')))
      ++i;
    if (i - start > static_cast<size_t>(2 * kMaxDepth)) {
      SourceLocation where{source.file, line, static_cast<int>(i - start + 1)};
      return Status::badInput(formatDiagnostic(where, "nesting deeper than 64 levels", source.text));
    }
    start = end + 1;
    ++line;
  }
  return Status::ok();
}

}  // namespace

StatusOr<YAML::Node> YamlSource::load() const {
  SP_RETURN_IF_ERROR(precheck(*this));
  try {
    YAML::Node root = YAML::Load(text);
    return root;
  } catch (const YAML::Exception& e) {
    SourceLocation where{file, e.mark.line + 1, e.mark.column + 1};
    if (e.mark.line < 0) where = {file, 0, 0};
    return Status::badInput(formatDiagnostic(where, "malformed YAML: " + e.msg, text));
  } catch (const std::bad_alloc&) {  // the size limit should make this unreachable
    return Status::badInput(file + ": error: ran out of memory reading the YAML (" + std::to_string(text.size()) +
                            " bytes)");
  }
}

Status readNumber(const YAML::Node& node, const YamlSource& source, const std::string& what,
                  const Range& range, double& out) {
  if (!node.IsScalar()) return source.error(node, what + " must be a number; got " + scalarText(node));
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    return source.error(node, what + " must be a number; got " + scalarText(node));
  }
  if (!std::isfinite(v)) return source.error(node, what + " must be a finite number; got " + scalarText(node));
  bool below = range.minExclusive ? v <= range.min : v < range.min;
  if (below || v > range.max)
    return source.error(node, what + " must be " + describeRange(range) + "; got " + formatNumber(v));
  out = v;
  return Status::ok();
}

Status readVec2(const YAML::Node& node, const YamlSource& source, const std::string& what,
                const Range& range, Eigen::Vector2d& out) {
  if (!node.IsSequence() || node.size() != 2)
    return source.error(node, what + " must be a list of two numbers [a, b]; got " + scalarText(node));
  double a = 0, b = 0;
  SP_RETURN_IF_ERROR(readNumber(node[0], source, what + "[0]", range, a));
  SP_RETURN_IF_ERROR(readNumber(node[1], source, what + "[1]", range, b));
  out = {a, b};
  return Status::ok();
}

Status readPolygon(const YAML::Node& node, const YamlSource& source, const std::string& what,
                   std::vector<Eigen::Vector2d>& out) {
  if (!node.IsSequence() || node.size() < 3)
    return source.error(node, what + " must be a list of at least three points [[x, y], ...]");
  if (node.size() > kMaxOutlinePoints)
    return source.error(node, what + " has " + std::to_string(node.size()) + " points; the limit is " +
                                  std::to_string(kMaxOutlinePoints) + " (see docs/scene-format.md, Limits)");
  out.clear();
  out.reserve(node.size());
  for (size_t i = 0; i < node.size(); ++i) {
    Eigen::Vector2d p;
    SP_RETURN_IF_ERROR(readVec2(node[i], source, what + "[" + std::to_string(i) + "]", Range{-1e6, 1e6, "m"}, p));
    out.push_back(p);
  }
  std::string problem = outlineProblem(out);
  if (!problem.empty()) return source.error(node, what + " " + problem);
  return Status::ok();  // either winding, kept as written: the point numbers stay the file's
}

YamlMap::YamlMap(const YAML::Node& node, const YamlSource& source, std::string path,
                 std::vector<std::string> knownKeys)
    : node_(node), source_(source), path_(std::move(path)), known_(std::move(knownKeys)) {
  std::string name = path_.empty() ? "the file" : "'" + path_ + "'";
  if (!node_.IsMap()) {
    status_ = source_.error(node_, name + " must be a mapping of keys to values; got " + scalarText(node_));
    return;
  }
  bool allText = true;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    std::string key = it->first.Scalar();
    allText = allText && it->first.IsScalar();
    entries_.emplace_back(key, it->second);
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string where = path_.empty() ? "at the top level" : "in '" + path_ + "'";
    std::string hint = didYouMean(key, known_);
    if (hint.empty()) {
      std::string all;
      for (auto& k : known_) all += (all.empty() ? "" : ", ") + k;
      hint = " (known keys: " + all + ")";
    }
    status_ = source_.error(it->first, "unknown key '" + key + "' " + where + hint);
    return;
  }
  indexed_ = allText;
}

bool YamlMap::has(const std::string& key) const {
  if (!indexed_) return node_.IsMap() && node_[key].IsDefined();
  for (auto& entry : entries_)
    if (entry.first == key) return entry.second.IsDefined();
  return false;
}

YAML::Node YamlMap::node(const std::string& key) const {
  if (!indexed_) return node_[key];
  // yaml-cpp's node[key] answers the first value under a key that equals it, or an undefined
  // node that names the key; an empty map gives the same undefined node without a search.
  for (auto& entry : entries_)
    if (entry.first == key) return entry.second;
  static thread_local const YAML::Node kEmptyMap(YAML::NodeType::Map);
  return kEmptyMap[key];
}

std::string YamlMap::pathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

Status YamlMap::missing(const std::string& key) const {
  std::string where = path_.empty() ? "at the top level" : "in '" + path_ + "'";
  return source_.error(node_, "missing key '" + key + "' " + where);
}

Status YamlMap::number(const std::string& key, double& out, const Range& range,
                       std::optional<double> fallback) const {
  if (!has(key)) {
    if (!fallback) return missing(key);
    out = *fallback;
    return Status::ok();
  }
  return readNumber(node(key), source_, pathOf(key), range, out);
}

Status YamlMap::integer(const std::string& key, long& out, const Range& range,
                        std::optional<long> fallback) const {
  if (!has(key)) {
    if (!fallback) return missing(key);
    out = *fallback;
    return Status::ok();
  }
  double v = 0;
  SP_RETURN_IF_ERROR(readNumber(node(key), source_, pathOf(key), range, v));
  if (v != std::floor(v)) return source_.error(node(key), pathOf(key) + " must be a whole number; got " + formatNumber(v));
  out = static_cast<long>(v);
  return Status::ok();
}

Status YamlMap::string(const std::string& key, std::string& out,
                       std::optional<std::string> fallback) const {
  if (!has(key)) {
    if (!fallback) return missing(key);
    out = *fallback;
    return Status::ok();
  }
  const YAML::Node& n = node(key);
  if (!n.IsScalar() || n.Scalar().empty())
    return source_.error(n, pathOf(key) + " must be a non-empty text; got " + scalarText(n));
  out = n.Scalar();
  return Status::ok();
}

Status YamlMap::boolean(const std::string& key, bool& out, std::optional<bool> fallback) const {
  if (!has(key)) {
    if (!fallback) return missing(key);
    out = *fallback;
    return Status::ok();
  }
  const YAML::Node& n = node(key);
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    out = n.as<bool>();
  } catch (const YAML::Exception&) {
    return source_.error(n, pathOf(key) + " must be true or false; got " + scalarText(n));
  }
  return Status::ok();
}

Status YamlMap::vec2(const std::string& key, Eigen::Vector2d& out, const Range& range,
                     std::optional<Eigen::Vector2d> fallback) const {
  if (!has(key)) {
    if (!fallback) return missing(key);
    out = *fallback;
    return Status::ok();
  }
  return readVec2(node(key), source_, pathOf(key), range, out);
}

Status YamlMap::choice(const std::string& key, std::string& out, const std::vector<std::string>& allowed,
                       std::optional<std::string> fallback) const {
  SP_RETURN_IF_ERROR(string(key, out, std::move(fallback)));
  if (std::find(allowed.begin(), allowed.end(), out) != allowed.end()) return Status::ok();
  std::string all;
  for (auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
  std::string hint = didYouMean(out, allowed);
  return source_.error(node(key), pathOf(key) + " must be one of " + all + "; got '" + out + "'" + hint);
}

}  // namespace sp
