// Diagnostics for bad input: "file:line:col: message", the offending line and a caret.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sp {

// A place in a source file; line and column count from 1 (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:col" (or "file" when the line is unknown).
  std::string str() const;
};

// Reads "file:line:col" (as SourceLocation::str writes it); a bare "file" gives line 0.
SourceLocation parseLocation(const std::string& where);

// The full message: location, "error: ", text, then the source line and a caret under the column.
std::string formatDiagnostic(const SourceLocation& where, const std::string& message,
                             std::string_view sourceText);

// Edit distance between two strings (letters compared case-blind; a swap of neighbours costs 1).
size_t editDistance(std::string_view a, std::string_view b);

// editDistance(a, b) when it is at most `cap`, else cap + 1 (found without the whole table).
size_t editDistanceUpTo(std::string_view a, std::string_view b, size_t cap);

// The candidate closest to `word` when it is close enough to be a likely typo, else "".
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// "; did you mean 'x'?" for the closest candidate, or "" when none is close.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace sp
