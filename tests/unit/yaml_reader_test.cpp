// YamlMap's lookups answer as yaml-cpp's node[key] does (the map keeps its own index of keys).
#include "stages/parse/yaml_reader.h"

#include <gtest/gtest.h>

namespace sp {
namespace {

YAML::Node parsed(const std::string& text) { return YAML::Load(text); }

TEST(YamlMap, EveryKeyAndAbsentKeyAnswersAsYamlCppDoes) {
  const std::string text = "fps: 25\nsize: [1.5, 2]\nname: stage left\nlantern:\n  size: 0.1\n";
  YamlSource src{"a.yaml", text};
  YAML::Node root = parsed(text);
  YamlMap m(root, src, "", {"fps", "size", "name", "lantern", "unused"});
  ASSERT_TRUE(m.status().isOk());
  const YAML::Node& constRoot = root;
  for (const char* key : {"fps", "size", "name", "lantern"}) {
    EXPECT_TRUE(m.has(key)) << key;
    EXPECT_TRUE(m.node(key).is(constRoot[key])) << key;  // the very node, not a copy
    EXPECT_EQ(m.node(key).Mark().line, constRoot[key].Mark().line) << key;
  }
  for (const char* key : {"unused", "Fps", "lantern.size"}) {
    EXPECT_FALSE(m.has(key)) << key;
    EXPECT_FALSE(m.node(key).IsDefined()) << key;
    EXPECT_EQ(m.node(key).IsDefined(), constRoot[key].IsDefined()) << key;
  }
  double fps = 0;
  EXPECT_TRUE(m.number("fps", fps, Range{1, 120, "fps"}).isOk());
  EXPECT_EQ(fps, 25);
  double missing = 0;
  EXPECT_TRUE(m.number("unused", missing, Range{0, 1, ""}, 0.5).isOk());
  EXPECT_EQ(missing, 0.5);
}

TEST(YamlMap, ARepeatedKeyGivesItsFirstValueLikeYamlCpp) {
  const std::string text = "fps: 25\nfps: 30\n";
  YamlSource src{"a.yaml", text};
  YAML::Node root = parsed(text);
  YamlMap m(root, src, "", {"fps"});
  const YAML::Node& constRoot = root;
  EXPECT_EQ(m.node("fps").Scalar(), constRoot["fps"].Scalar());
  EXPECT_EQ(m.node("fps").Scalar(), "25");
}

TEST(YamlMap, AMapWithAKeyThatIsNotTextStillAnswersAsYamlCpp) {
  const std::string text = "fps: 25\n[1, 2]: x\n";
  YamlSource src{"a.yaml", text};
  YAML::Node root = parsed(text);
  YamlMap m(root, src, "", {"fps"});
  EXPECT_FALSE(m.status().isOk());  // the list key is an unknown key
  EXPECT_TRUE(m.has("fps"));
  EXPECT_EQ(m.node("fps").Scalar(), "25");
  EXPECT_FALSE(m.has("x"));
}

TEST(YamlMap, ANodeThatIsNotAMapHasNoKeys) {
  const std::string text = "just text\n";
  YamlSource src{"a.yaml", text};
  YAML::Node root = parsed(text);
  YamlMap m(root, src, "", {"fps"});
  EXPECT_FALSE(m.status().isOk());
  EXPECT_FALSE(m.has("fps"));
}

}  // namespace
}  // namespace sp
