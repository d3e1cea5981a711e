#include "pipeline/diagnostic.h"

#include <algorithm>
#include <cctype>
#include <limits>

namespace sp {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column > 0 ? column : 1);
}

SourceLocation parseLocation(const std::string& where) {
  SourceLocation loc{where, 0, 0};
  auto last = where.find_last_of(':');
  if (last == std::string::npos) return loc;
  auto middle = where.find_last_of(':', last - 1);
  if (middle == std::string::npos) return loc;
  try {
    int line = std::stoi(where.substr(middle + 1, last - middle - 1));
    int column = std::stoi(where.substr(last + 1));
    return {where.substr(0, middle), line, column};
  } catch (const std::exception&) {
    return loc;
  }
}

std::string formatDiagnostic(const SourceLocation& where, const std::string& message,
                             std::string_view sourceText) {
  std::string out = where.str() + ": error: " + message;
  if (where.line <= 0) return out;
  // Find the line.
  size_t start = 0;
  for (int line = 1; line < where.line && start != std::string_view::npos; ++line) {
    start = sourceText.find('\n', start);
    if (start != std::string_view::npos) ++start;
  }
  if (start == std::string_view::npos || start > sourceText.size()) return out;
  size_t end = sourceText.find('\n', start);
  std::string_view text = sourceText.substr(start, end == std::string_view::npos ? end : end - start);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  out += "\n  ";
  out += text;
  out += "\n  ";
  int column = std::max(where.column, 1);
  for (int i = 1; i < column && static_cast<size_t>(i - 1) < text.size(); ++i)
    out += text[static_cast<size_t>(i - 1)] == '\t' ? '\t' : ' ';
  out += '^';
  return out;
}

size_t editDistanceUpTo(std::string_view a, std::string_view b, size_t cap) {
  // Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
  // neighbouring letters ("fsp" -> "fps") each cost 1. Every step changes the length by at most
  // one, so strings whose lengths differ by more than the cap are over it without a table.
  const size_t over = cap == std::numeric_limits<size_t>::max() ? cap : cap + 1;
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > cap) return over;
  auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  // Three rows of the table (the one being filled and the two before it, for the swaps) in one
  // allocation, not the whole table.
  const size_t width = b.size() + 1;
  std::vector<size_t> rows(3 * width);
  size_t* before = rows.data();
  size_t* last = before + width;
  size_t* row = last + width;
  for (size_t j = 0; j < width; ++j) last[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    size_t rowLow = row[0];
    for (size_t j = 1; j < width; ++j) {
      row[j] = std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
        row[j] = std::min(row[j], before[j - 2] + 1);
      rowLow = std::min(rowLow, row[j]);
    }
    // A cell is at least its upper neighbour, or the one two rows up plus one (a swap), so once
    // two rows in a row are over the cap, so is every later row.
    size_t lastLow = *std::min_element(last, last + width);
    if (rowLow > cap && lastLow > cap) return over;
    std::swap(before, last);
    std::swap(last, row);
  }
  return std::min(last[b.size()], over);
}

size_t editDistance(std::string_view a, std::string_view b) {
  return editDistanceUpTo(a, b, std::numeric_limits<size_t>::max());
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  // A match is accepted within a third of the longer of the word and the match, so no
  // candidate further than a third of the longest pair can be accepted: distances past that
  // cap need not be known exactly (a long mistyped key is dismissed by its length alone).
  size_t longest = word.size();
  for (auto& candidate : candidates) longest = std::max(longest, candidate.size());
  const size_t cap = std::max<size_t>(1, longest / 3);
  std::string best;
  size_t bestDistance = cap + 1;
  for (auto& candidate : candidates) {
    size_t d = editDistanceUpTo(word, candidate, cap);
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  size_t allowed = std::max<size_t>(1, std::max(word.size(), best.size()) / 3);
  return bestDistance <= allowed ? best : "";
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string match = closestMatch(word, candidates);
  return match.empty() ? "" : "; did you mean '" + match + "'?";
}

}  // namespace sp
