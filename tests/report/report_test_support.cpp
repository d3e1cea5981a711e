#include "tests/report/report_test_support.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "pipeline/stage_engine.h"

namespace sp::testing {

Scene smallScene() {
  Scene s;
  s.name = "tiny";
  s.file = "tiny.yaml";
  s.screen.size = {3.2, 1.8};
  s.screen.width = 320;
  s.screen.height = 180;
  s.screen.fps = 10;
  s.layers = {{"stage", 0.0}};
  SceneObject ground;
  ground.name = "ground";
  ground.layer = "stage";
  ground.outlines = {{{0, 0}, {3.2, 0}, {3.2, 0.25}, {0, 0.25}}};
  s.objects = {ground};
  Actor a;
  a.name = "scholar";
  a.layer = "stage";
  for (int i = 0; i < 2; ++i) {
    KeyFrame k;
    k.time = 2.0 * i;
    k.q[0] = 0.4 + 2.0 * i;
    k.q[1] = 0.6;
    a.keyframes.push_back(k);
  }
  s.actors = {a};
  s.pattern.groups = {{"near_arm", {3, 4}, {{-0.5, 0.5}, {0, 0.4}}, true},
                      {"far_arm", {5, 6}, {{-0.5, 0.5}, {0, 0.4}}, false}};
  return s;
}

std::string stampJson(const std::string& stage, const std::vector<std::string>& outputs, double seconds) {
  Stamp st;
  st.stage = stage;
  st.version = stage + "-1";
  st.key = "k";
  for (auto& o : outputs) st.outputs[o] = "h";
  st.seconds = seconds;
  return st.toJson();
}

std::string motionJson(int frames) {
  nlohmann::json j = {{"format", "shadowplay-motion/2"}, {"fps", 10}};
  nlohmann::json actor = {{"actor", "scholar"}, {"frames", nlohmann::json::array()}};
  for (int i = 0; i < frames; ++i) {
    std::vector<double> q(kDof, 0.0);
    q[0] = 0.4 + 0.1 * i;
    q[1] = 0.6;
    q[configIndexOfJoint(5)] = 0.1 * i;
    actor["frames"].push_back({{"t", i / 10.0}, {"q", q}});
  }
  j["actors"] = nlohmann::json::array({actor});
  return j.dump();
}

std::string solidPng(int w, int h, int b, int g, int r) {
  cv::Mat m(h, w, CV_8UC3, cv::Scalar(b, g, r));
  std::vector<unsigned char> png;
  cv::imencode(".png", m, png);
  return std::string(png.begin(), png.end());
}

}  // namespace sp::testing
