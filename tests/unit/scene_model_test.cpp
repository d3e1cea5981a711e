#include "pipeline/scene_model.h"

#include <gtest/gtest.h>

namespace sp {

TEST(SceneJsonWithout, DropsOnlyTheNamedSections) {
  const std::string text = R"({"name":"bridge","render":{"rods":true},"screen":{"fps":25},"video":{"quality":90}})";
  EXPECT_EQ(sceneJsonWithout(text, {"video"}), R"({"name":"bridge","render":{"rods":true},"screen":{"fps":25}})");
  EXPECT_EQ(sceneJsonWithout(text, {"render", "video"}), R"({"name":"bridge","screen":{"fps":25}})");
  // A quality edit leaves the text a planner keys on unchanged; a screen edit does not.
  const std::string otherQuality = R"({"name":"bridge","render":{"rods":true},"screen":{"fps":25},"video":{"quality":40}})";
  const std::string otherFps = R"({"name":"bridge","render":{"rods":true},"screen":{"fps":50},"video":{"quality":90}})";
  EXPECT_EQ(sceneJsonWithout(text, {"video"}), sceneJsonWithout(otherQuality, {"video"}));
  EXPECT_NE(sceneJsonWithout(text, {"video"}), sceneJsonWithout(otherFps, {"video"}));
}

TEST(SceneJsonWithout, LeavesTextThatIsNotAnObjectAsItIs) {
  EXPECT_EQ(sceneJsonWithout("not json {", {"video"}), "not json {");
  EXPECT_EQ(sceneJsonWithout("[1,2]", {"video"}), "[1,2]");
}

}  // namespace sp
