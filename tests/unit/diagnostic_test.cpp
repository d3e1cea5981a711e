#include "pipeline/diagnostic.h"

#include <gtest/gtest.h>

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

}  // namespace sp
