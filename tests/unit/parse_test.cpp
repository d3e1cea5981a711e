// Parse-stage tests: the shipped scenes parse, and every kind of bad input gets its exact message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>

#include "pipeline/input_limits.h"
#include "stages/parse/scene_parser.h"

namespace sp {

namespace {

// The scholar in the explicit form and the scene textures and scenery, copied into a fake file system, plus a
// scene text.
class ParseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    RealFileSystem real;
    for (auto& dir : {"scenes/textures", "scenes/scenery"})
      for (auto& entry : std::filesystem::recursive_directory_iterator(dir))
        if (entry.is_regular_file()) fs.files[entry.path().string()] = *real.readFile(entry.path().string());
    // The scholar in the explicit form (outline, mesh, texture), where the scene expects the puppet.
    const std::string explicitScholar = "tests/assets/explicit-scholar";
    for (auto& entry : std::filesystem::recursive_directory_iterator(explicitScholar))
      if (entry.is_regular_file())
        fs.files["puppets/scholar" + entry.path().string().substr(explicitScholar.size())] =
            *real.readFile(entry.path().string());
    base = *real.readFile("scenes/terrain.yaml");
    puppet = fs.files["puppets/scholar/puppet.yaml"];
  }

  // Parses `text` as scenes/t.yaml; returns the error message ("" when it parsed).
  std::string errorOf(const std::string& text) {
    fs.files["scenes/t.yaml"] = text;
    ParseDeps deps;
    auto scene = parseSceneFile(fs, "scenes/t.yaml", deps);
    return scene.isOk() ? "" : scene.status().message();
  }
  // The same with a changed puppet file.
  std::string puppetErrorOf(const std::string& puppetText) {
    fs.files["puppets/scholar/puppet.yaml"] = puppetText;
    return errorOf(base);
  }
  // `base` with the first occurrence of `from` replaced by `to`.
  std::string edit(const std::string& from, const std::string& to, const std::string* text = nullptr) {
    std::string s = text ? *text : base;
    auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }

  FakeFileSystem fs;
  std::string base, puppet;
};

}  // namespace

TEST(ShippedScenes, AllThreeParse) {
  RealFileSystem fs;
  for (auto* name : {"scenes/bridge.yaml", "scenes/boiler.yaml", "scenes/terrain.yaml"}) {
    ParseDeps deps;
    auto scene = parseSceneFile(fs, name, deps);
    ASSERT_TRUE(scene.isOk()) << scene.status().message();
    EXPECT_EQ(scene->actors.size(), 1u);
    EXPECT_EQ(scene->actors[0].puppet.joints.size(), 10u);
    EXPECT_GE(deps.files.size(), 11u);  // the puppet file and its ten textures at least
    EXPECT_TRUE(scene->pattern.enabled);
  }
}

TEST_F(ParseTest, NormalisesUnitsAndFillsTheStartFromRest) {
  fs.files["scenes/t.yaml"] = edit("{t: 0, x: 0.4, y: 0.53,", "{t: 0, x: 0.4, y: 0.53, j3: 45,");
  ParseDeps deps;
  auto scene = parseSceneFile(fs, "scenes/t.yaml", deps);
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  const KeyFrame& start = scene->actors[0].keyframes[0];
  EXPECT_NEAR(*start.q[configIndexOfJoint(3)], M_PI / 4, 1e-12);
  for (auto& q : start.q) EXPECT_TRUE(q.has_value());
  const KeyFrame& goal = scene->actors[0].keyframes[1];
  EXPECT_FALSE(goal.q[configIndexOfJoint(3)].has_value());  // free
  EXPECT_EQ(start.where, "scenes/t.yaml:41:9");
  EXPECT_EQ(scene->actors[0].puppet.joint(8).parent, 7);
  EXPECT_NEAR(scene->actors[0].puppet.joint(3).maxAngle, 70 * M_PI / 180, 1e-12);
}

TEST_F(ParseTest, UnknownTopLevelKeySuggestsTheRightOne) {
  EXPECT_EQ(errorOf(edit("lantern:", "lantren:")),
            "scenes/t.yaml:8:1: error: unknown key 'lantren' at the top level; did you mean 'lantern'?\n"
            "  lantren:\n"
            "  ^");
}

TEST_F(ParseTest, UnknownNestedKeySuggestsTheRightOne) {
  EXPECT_EQ(errorOf(edit("  fps: 25", "  fsp: 25")),
            "scenes/t.yaml:7:3: error: unknown key 'fsp' in 'screen'; did you mean 'fps'?\n"
            "    fsp: 25\n"
            "    ^");
}

TEST_F(ParseTest, UnknownKeyWithNoNearMatchListsTheKnownKeys) {
  EXPECT_EQ(errorOf(edit("  fps: 25", "  banana: 25")),
            "scenes/t.yaml:7:3: error: unknown key 'banana' in 'screen' (known keys: size, resolution, fps)\n"
            "    banana: 25\n"
            "    ^");
}

TEST_F(ParseTest, MalformedYamlIsLocated) {
  std::string message = errorOf(edit("  fps: 25", "  fps: [25"));
  EXPECT_EQ(message.rfind("scenes/t.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("error: malformed YAML: "), std::string::npos) << message;
}

TEST_F(ParseTest, WrongTypeNamesTheKeyAndTheValue) {
  EXPECT_EQ(errorOf(edit("  fps: 25", "  fps: fast")),
            "scenes/t.yaml:7:8: error: screen.fps must be a number; got 'fast'\n"
            "    fps: fast\n"
            "         ^");
}

TEST_F(ParseTest, OutOfRangeAndNanAreRefused) {
  EXPECT_EQ(errorOf(edit("  fps: 25", "  fps: 0")),
            "scenes/t.yaml:7:8: error: screen.fps must be between 1 and 120 frames/s; got 0\n"
            "    fps: 0\n"
            "         ^");
  EXPECT_EQ(errorOf(edit("  size: 0.12", "  size: .nan")),
            "scenes/t.yaml:11:9: error: lantern.size must be a finite number; got '.nan'\n"
            "    size: .nan\n"
            "          ^");
}

TEST_F(ParseTest, MissingKey) {
  EXPECT_EQ(errorOf(edit("  distance: 1.0\n", "")),
            "scenes/t.yaml:9:3: error: missing key 'distance' in 'lantern'\n"
            "    position: [1.7, 1.1]\n"
            "    ^");
}

TEST_F(ParseTest, KeyFrameOffScreen) {
  EXPECT_EQ(errorOf(edit("{t: 9, x: 2.7, y: 0.7,", "{t: 9, x: 3.7, y: 0.7,")),
            "scenes/t.yaml:42:19: error: key frame 2 (t = 9 s) puts the pelvis outside the screen: x = 3.7 m, "
            "but the screen spans 0 to 3.2 m in x\n"
            "        - {t: 9, x: 3.7, y: 0.7, j7: 40, j8: -80, j9: 40, j10: -80}\n"
            "                    ^");
}

TEST_F(ParseTest, JointAngleOutsideItsLimits) {
  EXPECT_EQ(errorOf(edit("{t: 9, x: 2.7, y: 0.7,", "{t: 9, x: 2.7, y: 0.7, j4: 120,")),
            "scenes/t.yaml:42:36: error: key frame 2 (t = 9 s): j4 = 120 deg is outside the limits of joint 4 "
            "'near_forearm' [-10, 100] deg\n"
            "        - {t: 9, x: 2.7, y: 0.7, j4: 120, j7: 40, j8: -80, j9: 40, j10: -80}\n"
            "                                     ^");
}

TEST_F(ParseTest, KeyFramesMustMoveForwardInTime) {
  std::string message = errorOf(edit("{t: 9, x: 2.7", "{t: 0, x: 2.7"));
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "scenes/t.yaml:42:13: error: key frame 2 (t = 0 s) must come after the key frame before it (t = 0 s)");
}

TEST_F(ParseTest, LayerThatDoesNotExist) {
  EXPECT_EQ(errorOf(edit("    layer: stage\n    keyframes", "    layer: stag\n    keyframes")),
            "scenes/t.yaml:39:12: error: layer 'stag' does not exist; did you mean 'stage'? (layers: sky, stage, decor)\n"
            "      layer: stag\n"
            "             ^");
}

TEST_F(ParseTest, LayerBehindTheLantern) {
  std::string message = errorOf(edit("{name: sky, depth: 0.5}", "{name: sky, depth: 1.5}"));
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "scenes/t.yaml:15:24: error: layer 'sky' at depth 1.5 m is not between the screen and the lantern "
            "(lantern.distance is 1 m)");
}

TEST_F(ParseTest, MissingPuppetFile) {
  std::string message = errorOf(edit("../puppets/scholar/puppet.yaml", "../puppets/nobody/puppet.yaml"));
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "scenes/t.yaml:38:13: error: puppet file '../puppets/nobody/puppet.yaml' not found (looked for "
            "puppets/nobody/puppet.yaml)");
}

TEST_F(ParseTest, MissingMeshFile) {
  std::string message = puppetErrorOf(edit("mesh: meshes/skirt.obj", "mesh: meshes/skrt.obj", &puppet));
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "puppets/scholar/puppet.yaml:17:13: error: mesh file 'meshes/skrt.obj' not found (looked for "
            "puppets/scholar/meshes/skrt.obj)");
}

TEST_F(ParseTest, CorruptMeshAndTextureFiles) {
  fs.files["puppets/scholar/meshes/skirt.obj"] = "this is not a mesh";
  std::string message = errorOf(base);
  EXPECT_NE(message.find("puppets/scholar/puppet.yaml:17:13: error: mesh file 'puppets/scholar/meshes/skirt.obj' "
                         "cannot be loaded"),
            std::string::npos)
      << message;
  SetUp();
  fs.files["puppets/scholar/textures/skirt.png"] = "\x89PNG broken";
  message = errorOf(base);
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "puppets/scholar/puppet.yaml:18:16: error: texture file 'puppets/scholar/textures/skirt.png' is not a "
            "readable image");
}

TEST_F(ParseTest, MissingTextureFile) {
  std::string message = puppetErrorOf(edit("texture: textures/skirt.png", "texture: textures/none.png", &puppet));
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "puppets/scholar/puppet.yaml:18:16: error: texture file 'textures/none.png' not found (looked for "
            "puppets/scholar/textures/none.png)");
}

TEST_F(ParseTest, JointsThatFormACycle) {
  std::string cyclic = edit("    parent: 2\n", "    parent: 4\n", &puppet);
  std::string message = puppetErrorOf(cyclic);
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "puppets/scholar/puppet.yaml:36:13: error: joints 3, 4 form a cycle through their parents")
      << message;
}

TEST_F(ParseTest, MissingJoint) {
  std::string text = puppet;
  auto from = text.find("  - id: 6");
  auto to = text.find("  - id: 7");
  text.erase(from, to - from);
  std::string message = puppetErrorOf(text);
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "puppets/scholar/puppet.yaml:9:3: error: the puppet has no joint 6 (forearm); a puppet has the ten "
            "joints 1-10 of the paper's Figure 4");
}

TEST_F(ParseTest, PatternLimitsBeyondTheJointsOwn) {
  std::string message = errorOf(edit("joints: [3, 4], limits: [[-30, 30]", "joints: [3, 4], limits: [[-80, 30]"));
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "scenes/t.yaml:46:49: error: swing limits [-80, 30] deg go beyond joint 3 'near_upper_arm' limits [-70, "
            "70] deg");
}

TEST_F(ParseTest, ChoiceSuggests) {
  std::string message = errorOf(base + "timing:\n  easing: eaze\n");
  EXPECT_EQ(message.substr(0, message.find('\n')),
            "scenes/t.yaml:54:11: error: timing.easing must be one of walk, ease, linear; got 'eaze'; did you mean 'ease'?");
}

// ---- hostile input (issue 19) ----

std::string firstLine(const std::string& message) { return message.substr(0, message.find('\n')); }

TEST_F(ParseTest, PuppetThatIsNotARegularFileIsLocatedAtItsLine) {
  fs.specialFiles["puppets/scholar/puppet.yaml"] = "a character device";
  EXPECT_EQ(firstLine(errorOf(base)),
            "scenes/t.yaml:38:13: error: puppet file '../puppets/scholar/puppet.yaml' cannot be read: it is a "
            "character device, not a regular file");
}

TEST_F(ParseTest, OversizedPuppetMeshAndTextureAreRefusedBeforeParsing) {
  fs.files["puppets/scholar/puppet.yaml"] = std::string(kMaxYamlFileBytes + 1, '#');
  EXPECT_EQ(firstLine(errorOf(base)),
            "scenes/t.yaml:38:13: error: puppet file '../puppets/scholar/puppet.yaml' cannot be read: it is 3.0 MB; "
            "the limit for this file is 3.0 MB");
  SetUp();
  fs.files["puppets/scholar/meshes/skirt.obj"] = std::string(kMaxMeshFileBytes + 1, ' ');
  EXPECT_EQ(firstLine(errorOf(base)),
            "puppets/scholar/puppet.yaml:17:13: error: mesh file 'meshes/skirt.obj' cannot be read: it is 32 MB; "
            "the limit for this file is 32 MB");
  SetUp();
  fs.specialFiles["puppets/scholar/textures/skirt.png"] = "a FIFO (named pipe)";
  EXPECT_EQ(firstLine(errorOf(base)),
            "puppets/scholar/puppet.yaml:18:16: error: texture file 'textures/skirt.png' cannot be read: it is a "
            "FIFO (named pipe), not a regular file");
}

TEST_F(ParseTest, SceneFileThatIsAFolderNamesTheFile) {
  fs.files["scenes/dir.yaml/inside"] = "x";
  ParseDeps deps;
  auto scene = parseSceneFile(fs, "scenes/dir.yaml", deps);
  ASSERT_FALSE(scene.isOk());
  EXPECT_EQ(scene.status().message(), "scenes/dir.yaml: error: cannot read the scene file: it is a folder, not a regular file");
}

TEST_F(ParseTest, FilmLongerThanTheLimitsIsRefusedAtItsKeyFrame) {
  EXPECT_EQ(firstLine(errorOf(edit("{t: 9, x: 2.7", "{t: 14401, x: 2.7"))),
            "scenes/t.yaml:42:13: error: key frame 2 (t = 14401 s) makes the film 4.00028 hours long; the limit is 4 "
            "hours (see docs/scene-format.md, Limits)");
  std::string fast = edit("fps: 25", "fps: 120");
  EXPECT_EQ(firstLine(errorOf(edit("{t: 9, x: 2.7", "{t: 3001, x: 2.7", &fast))),
            "scenes/t.yaml:42:13: error: key frame 2 (t = 3001 s) makes the film 360120 frames long at 120 frames/s; "
            "the limit is 360000 frames (see docs/scene-format.md, Limits)");
  EXPECT_EQ(errorOf(edit("{t: 9, x: 2.7", "{t: 3000, x: 2.7", &fast)), "");  // exactly at the limit
}

TEST_F(ParseTest, OutlineFaultsAreNamed) {
  const std::string rocks = "[[0.95, 0.23], [1.0, 0.28], [1.07, 0.3], [1.13, 0.27], [1.16, 0.235]]";  // the first rock
  auto problem = [&](const std::string& outline) { return firstLine(errorOf(edit(rocks, outline))); };
  EXPECT_EQ(problem("[[0, 0], [1, 1], [1, 0], [0, 1]]"),
            "scenes/t.yaml:30:9: error: objects[2].polygons[0] crosses itself: edge 0-1 meets edge 2-3 at (0.5, 0.5)");
  EXPECT_EQ(problem("[[0, 0], [1, 0], [1, 0], [0, 1]]"),
            "scenes/t.yaml:30:9: error: objects[2].polygons[0] repeats a point: points 1 and 2 are both (1, 0)");
  EXPECT_EQ(problem("[[0, 0], [1, 0], [2, 0]]"),
            "scenes/t.yaml:30:9: error: objects[2].polygons[0] has no area (its points are on a line)");
  EXPECT_EQ(problem("[[0, 0], [2, 0], [1, 0], [1, 1]]"),
            "scenes/t.yaml:30:9: error: objects[2].polygons[0] folds back on itself at point 1 (2, 0): the edges on "
            "either side of it run along each other");
}

TEST_F(ParseTest, ClockwiseOutlineIsAcceptedAsWritten) {
  const std::string rocks = "[[0.95, 0.23], [1.0, 0.28], [1.07, 0.3], [1.13, 0.27], [1.16, 0.235]]";  // the first rock
  fs.files["scenes/t.yaml"] = edit(rocks, "[[0, 0], [0, 1], [1, 1], [1, 0]]");
  ParseDeps deps;
  auto scene = parseSceneFile(fs, "scenes/t.yaml", deps);
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  const Polygon& outline = scene->objects[2].outlines[0];
  ASSERT_EQ(outline.size(), 4u);
  double area = 0;
  for (size_t i = 0; i < outline.size(); ++i) {
    const auto& a = outline[i];
    const auto& b = outline[(i + 1) % outline.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  EXPECT_LT(area, 0);  // still clockwise: point numbers stay those of the file
  EXPECT_EQ(outline[1], Eigen::Vector2d(0, 1));
}

TEST_F(ParseTest, TooManyOutlinePointsInTheSceneIsRefusedBeforeReadingThem) {
  std::string points;
  for (std::uint64_t i = 0; i < kMaxOutlinePoints / 2 + 1; ++i)
    points += (i ? ", [" : "[[") + std::to_string(1.0 + std::cos(2 * M_PI * i / (kMaxOutlinePoints / 2 + 1))) + ", " +
              std::to_string(1.0 + std::sin(2 * M_PI * i / (kMaxOutlinePoints / 2 + 1))) + "]";
  points += "]";
  const std::string rocks = "      - [[0.95, 0.23], [1.0, 0.28], [1.07, 0.3], [1.13, 0.27], [1.16, 0.235]]";
  std::string text = edit(rocks, "      - " + points + "\n      - " + points);
  std::string message = firstLine(errorOf(text));
  // 2 x 50001 points, the ground's 12 and the moon's 35 (traced from its image) before them.
  EXPECT_NE(message.find("error: objects[2].polygons[1] brings the scene's outlines to 100049 points; the limit is "
                         "100000"),
            std::string::npos)
      << message.substr(0, 300);
}

}  // namespace sp

namespace sp {

// The bridge's soundtrack and captions: every clip decoded and hashed, the captions in order,
// and both kept through scene.json.
TEST(ShippedScenes, BridgeHasItsSoundtrackAndCaptions) {
  RealFileSystem fs;
  ParseDeps deps;
  auto scene = parseSceneFile(fs, "scenes/bridge.yaml", deps);
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  ASSERT_EQ(scene->audio.size(), 6u);
  EXPECT_EQ(scene->audio[0].file, "scenes/sound/gong.flac");
  EXPECT_EQ(scene->audio[0].fileHash.size(), 64u);
  EXPECT_EQ(scene->audio[4].fadeIn, 0.05);
  EXPECT_EQ(scene->audio[4].gain, -1);
  ASSERT_EQ(scene->captions.size(), 2u);
  EXPECT_EQ(scene->captions[0].text, "书生过桥");
  EXPECT_EQ(scene->video.captions, "track");
  bool discovered = false;
  for (auto& f : deps.files) discovered = discovered || f == "scenes/sound/pluck.mp3";
  EXPECT_TRUE(discovered) << "a clip edit must rerun parse";
  auto again = sceneFromJson(sceneToJson(*scene));
  ASSERT_TRUE(again.isOk());
  EXPECT_EQ(sceneToJson(*again), sceneToJson(*scene));
  EXPECT_EQ(again->audio[5].start, 8.6);
  EXPECT_EQ(again->captions[1].end, 8.5);
}

}  // namespace sp

namespace sp {

// A second actor with its own pattern and an avoid; the first keeps the scene's pattern. The
// avoid's location goes to sourcemap.json, not scene.json, and survives the JSON round trip.
TEST_F(ParseTest, AnActorsOwnPatternAndAvoidAreKept) {
  const std::string second =
      "  - name: pupil\n    puppet: ../puppets/scholar/puppet.yaml\n    layer: stage\n    avoid: [scholar]\n"
      "    pattern:\n      stride: 0.4\n      groups:\n"
      "        - {name: near_arm, joints: [3, 4], limits: [[-10, 10], [0, 20]]}\n"
      "    keyframes:\n      - {t: 0, x: 2.9, y: 0.76}\n      - {t: 9, x: 2.9, y: 0.76}\npattern:";
  fs.files["scenes/t.yaml"] = edit("pattern:", second);
  ParseDeps deps;
  auto scene = parseSceneFile(fs, "scenes/t.yaml", deps);
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  ASSERT_EQ(scene->actors.size(), 2u);
  const Actor &scholar = scene->actors[0], &pupil = scene->actors[1];
  EXPECT_FALSE(scholar.pattern.has_value());
  EXPECT_EQ(scene->patternOf(scholar).stride, 0.7);
  ASSERT_TRUE(pupil.pattern.has_value());
  EXPECT_EQ(scene->patternOf(pupil).stride, 0.4);
  ASSERT_EQ(scene->patternOf(pupil).groups.size(), 1u);
  EXPECT_NEAR(scene->patternOf(pupil).groups[0].limits[0].second, 10 * M_PI / 180, 1e-12);
  EXPECT_EQ(pupil.avoid, (std::vector<std::string>{"scholar"}));
  ASSERT_EQ(pupil.avoidWhere.size(), 1u);
  EXPECT_EQ(pupil.avoidWhere[0].substr(0, 14), "scenes/t.yaml:");
  auto back = sceneFromJson(sceneToJson(*scene));
  ASSERT_TRUE(back.isOk()) << back.status().message();
  EXPECT_EQ(back->actors[1].avoid, pupil.avoid);
  EXPECT_TRUE(back->actors[1].avoidWhere.empty());  // locations live in sourcemap.json
  EXPECT_EQ(back->patternOf(back->actors[1]).stride, 0.4);
  EXPECT_FALSE(back->actors[0].pattern.has_value());
  EXPECT_EQ(sceneToJson(*back), sceneToJson(*scene));
}

// Hands out what YamlSource::load gives, noting the files asked for; a file named in
// `replaced` gets the tree of the text given there instead, or the Status given there.
class StandInYamlLoader : public YamlLoader {
 public:
  StatusOr<YAML::Node> load(const YamlSource& source) override {
    files.push_back(source.file);
    auto text = replaced.find(source.file);
    if (text != replaced.end()) return YamlSource{source.file, text->second}.load();
    auto status = refused.find(source.file);
    if (status != refused.end()) return status->second;
    return source.load();
  }
  std::vector<std::string> files;
  std::map<std::string, std::string> replaced;
  std::map<std::string, Status> refused;
};

TEST_F(ParseTest, TheSceneAndItsPuppetFileAreLoadedThroughTheGivenYamlLoader) {
  fs.files["scenes/t.yaml"] = base;
  StandInYamlLoader loader;
  ParseDeps deps;
  deps.yaml = &loader;
  auto scene = parseSceneFile(fs, "scenes/t.yaml", deps);
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  EXPECT_EQ(loader.files, (std::vector<std::string>{"scenes/t.yaml", "puppets/scholar/puppet.yaml"}));
  ParseDeps direct;
  auto fresh = parseSceneFile(fs, "scenes/t.yaml", direct);
  ASSERT_TRUE(fresh.isOk());
  EXPECT_EQ(sceneToJson(*scene), sceneToJson(*fresh));
  EXPECT_EQ(deps.files, direct.files);
}

TEST_F(ParseTest, TheParserReadsTheTreeTheYamlLoaderGivesAndItsErrors) {
  fs.files["scenes/t.yaml"] = base;
  StandInYamlLoader loader;
  loader.replaced["scenes/t.yaml"] = edit("fps: 25", "fps: 30");
  ParseDeps deps;
  deps.yaml = &loader;
  auto scene = parseSceneFile(fs, "scenes/t.yaml", deps);
  ASSERT_TRUE(scene.isOk()) << scene.status().message();
  EXPECT_EQ(scene->screen.fps, 30);  // the loader's tree, not the file's text (fps: 25)
  loader.refused["puppets/scholar/puppet.yaml"] = Status::badInput("puppets/scholar/puppet.yaml:1:1: error: no");
  auto refused = parseSceneFile(fs, "scenes/t.yaml", deps);
  ASSERT_FALSE(refused.isOk());
  EXPECT_EQ(refused.status().message(), "puppets/scholar/puppet.yaml:1:1: error: no");
}

}  // namespace sp
