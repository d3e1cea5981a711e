// The report's drawings: spacing of contact-sheet picks, escaping, and where the SVG puts things.
#include <gtest/gtest.h>

#include <regex>

#include "stages/report/contact_sheet.h"
#include "stages/report/svg_charts.h"
#include "tests/report/report_test_support.h"

namespace sp {
namespace {

ActorMotion rampMotion(int frames) {
  ActorMotion m;
  m.actor = "scholar";
  m.source = "motion.json";
  for (int i = 0; i < frames; ++i) {
    TimedPose p;
    p.t = i / 10.0;
    p.q.assign(kDof, 0.0);
    p.q[0] = 0.4 + 0.1 * i;
    p.q[1] = 0.6;
    p.q[static_cast<size_t>(configIndexOfJoint(5))] = 0.1 * i;
    m.frames.push_back(p);
  }
  return m;
}

// The points attribute of the first polyline with the class.
std::string pointsOf(const std::string& svg, const std::string& cls) {
  std::smatch m;
  std::regex re("class=\"" + cls + "\"[^>]*points=\"([^\"]*)\"");
  return std::regex_search(svg, m, re) ? m[1].str() : "";
}

TEST(EvenlySpaced, IncludesBothEndsAndNeverRepeats) {
  EXPECT_EQ(evenlySpaced(30, 4), (std::vector<size_t>{0, 9, 19, 29}));
  EXPECT_EQ(evenlySpaced(3, 12), (std::vector<size_t>{0, 1, 2}));
  EXPECT_EQ(evenlySpaced(5, 1), (std::vector<size_t>{0}));
  EXPECT_TRUE(evenlySpaced(0, 4).empty());
}

TEST(EscapeXml, EscapesMarkup) { EXPECT_EQ(escapeXml("a<b & \"c\"'"), "a&lt;b &amp; &quot;c&quot;&#39;"); }

TEST(ArmJoints, ComeFromTheSwingGroups) { EXPECT_EQ(armJoints(testing::smallScene()), (std::vector<int>{3, 4, 5, 6})); }

TEST(JointPlot, DrawsEveryArmJointOneVertexPerFrameJointFiveBold) {
  std::string svg = jointPlotSvg(testing::smallScene(), rampMotion(21), 5);
  for (int j : {3, 4, 5, 6}) EXPECT_NE(svg.find("class=\"joint joint-" + std::to_string(j) + "\""), std::string::npos);
  std::string pts = pointsOf(svg, "joint joint-5");
  EXPECT_EQ(std::count(pts.begin(), pts.end(), ','), 21);
  EXPECT_NE(svg.find("class=\"joint joint-5\" fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"2.5\""), std::string::npos);
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 10, true);
  // Two key frames -> two vertical key-frame lines.
  size_t lines = 0;
  for (size_t at = svg.find("class=\"keyframe\""); at != std::string::npos; at = svg.find("class=\"keyframe\"", at + 1)) ++lines;
  EXPECT_EQ(lines, 2u);
  // Joint 5 rises (0 .. 2 rad = 114.6 deg) while joint 3 stays at 0: its last vertex is higher (smaller y).
  auto lastY = [&](const std::string& p) { return std::stod(p.substr(p.rfind(',') + 1)); };
  EXPECT_LT(lastY(pts), lastY(pointsOf(svg, "joint joint-3")));
}

TEST(PelvisPath, MapsWorldToPixelsWithYUp) {
  ActorMotion m = rampMotion(3);
  std::string svg = pelvisPathSvg(testing::smallScene(), {m});
  // 760 px for 3.2 m: x 0.4 -> 95, y 0.6 -> 427.5 - 142.5 = 285.
  EXPECT_EQ(pointsOf(svg, "pelvis-path").substr(0, 12), "95.00,285.00");
  EXPECT_NE(svg.find("<circle class=\"keyframe\" cx=\"95.00\" cy=\"285.00\""), std::string::npos);
  EXPECT_NE(svg.find("<circle class=\"keyframe\" cx=\"570.00\" cy=\"285.00\""), std::string::npos);
  EXPECT_NE(svg.find("<title>ground (stage)</title>"), std::string::npos);
  EXPECT_EQ(pelvisPathSvg(testing::smallScene(), {}).find("pelvis-path"), std::string::npos);
}

}  // namespace
}  // namespace sp
