#include "pipeline/diagnostic.h"

#include <gtest/gtest.h>

#include <random>

namespace sp {

TEST(Diagnostic, FormatsLocationLineAndCaret) {
  std::string text = "screen:\n  fsp: 25\n";
  EXPECT_EQ(formatDiagnostic({"a.yaml", 2, 3}, "unknown key 'fsp'", text),
            "a.yaml:2:3: error: unknown key 'fsp'\n    fsp: 25\n    ^");
}

TEST(Diagnostic, WithoutLineGivesOnlyTheFile) {
  EXPECT_EQ(formatDiagnostic({"a.yaml", 0, 0}, "cannot read", "x"), "a.yaml: error: cannot read");
}

TEST(Diagnostic, LineBeyondTheTextGivesNoSourceLine) {
  EXPECT_EQ(formatDiagnostic({"a.yaml", 9, 1}, "m", "one line"), "a.yaml:9:1: error: m");
}

TEST(Diagnostic, EditDistance) {
  EXPECT_EQ(editDistance("lantern", "lantren"), 1u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("fps", "FPS"), 0u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("fsp", "fps"), 1u);             // a swap of neighbours
  EXPECT_EQ(editDistance("ca", "abc"), 3u);              // no swap after an insertion (alignment)
  EXPECT_EQ(editDistance("pivot_pxx", "pivot_px"), 1u);
  EXPECT_EQ(editDistance(std::string(3000, 'a'), "name"), 2999u);  // a long fuzzed key
}

TEST(Diagnostic, DidYouMeanPicksTheClosestPlausibleKey) {
  std::vector<std::string> keys{"screen", "lantern", "layers"};
  EXPECT_EQ(didYouMean("lantren", keys), "; did you mean 'lantern'?");
  EXPECT_EQ(didYouMean("scren", keys), "; did you mean 'screen'?");
  EXPECT_EQ(didYouMean("zzzzzzzz", keys), "");
}

TEST(Diagnostic, EditDistanceUpToIsExactWithinTheCapAndCapPlusOneBeyond) {
  EXPECT_EQ(editDistanceUpTo("kitten", "sitting", 3), 3u);
  EXPECT_EQ(editDistanceUpTo("kitten", "sitting", 2), 3u);  // over: cap + 1
  EXPECT_EQ(editDistanceUpTo("kitten", "sitting", 1), 2u);
  EXPECT_EQ(editDistanceUpTo("fsp", "fps", 1), 1u);
  EXPECT_EQ(editDistanceUpTo("", "", 0), 0u);
  EXPECT_EQ(editDistanceUpTo(std::string(3000, 'a'), "name", 1000), 1001u);  // by length alone
  // Over the cap only late in the word: the rows must not be given up on too early.
  EXPECT_EQ(editDistanceUpTo("abcdefgh", "xbcdefgh", 1), 1u);
  EXPECT_EQ(editDistanceUpTo("abcdefgh", "abcdefxy", 1), 2u);
}

// The slow answer closestMatch must keep giving: the whole table for every candidate.
std::string closestMatchByFullTables(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestDistance = std::string::npos;
  for (auto& candidate : candidates) {
    size_t d = editDistance(word, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  return bestDistance <= std::max<size_t>(1, std::max(word.size(), best.size()) / 3) ? best : "";
}

TEST(Diagnostic, CappedDistancesPickTheSameMatchAsFullTables) {
  std::mt19937 random(7);
  auto text = [&](size_t most) {
    std::string s(std::uniform_int_distribution<size_t>(0, most)(random), 'a');
    for (char& c : s) c = "abcAB_"[std::uniform_int_distribution<int>(0, 5)(random)];
    return s;
  };
  int matched = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::vector<std::string> candidates;
    for (int i = 0; i < 5; ++i) candidates.push_back(text(9));
    std::string word = trial % 2 ? text(12) : candidates[trial % 5];
    if (trial % 4 == 0 && !word.empty()) word[word.size() / 2] = 'z';  // a typo of a candidate
    std::string expected = closestMatchByFullTables(word, candidates);
    ASSERT_EQ(closestMatch(word, candidates), expected) << "word '" << word << "'";
    matched += !expected.empty();
  }
  EXPECT_GT(matched, 1000);  // the trials exercise accepted matches, not only rejections
}

}  // namespace sp
