#include "pipeline/scene_model.h"

#include <nlohmann/json.hpp>

namespace sp {

using nlohmann::json;

std::string configEntryName(int index) {
  if (index == 0) return "x";
  if (index == 1) return "y";
  if (index == 2) return "theta";
  return "j" + std::to_string(index - 1);
}

const Layer* Scene::findLayer(const std::string& layerName) const {
  for (auto& layer : layers)
    if (layer.name == layerName) return &layer;
  return nullptr;
}

}  // namespace sp

// JSON conversions, found by nlohmann through argument-dependent lookup.
namespace Eigen {
static void to_json(nlohmann::json& j, const Vector2d& v) { j = nlohmann::json::array({v.x(), v.y()}); }
static void from_json(const nlohmann::json& j, Vector2d& v) { v = {j.at(0).get<double>(), j.at(1).get<double>()}; }
static void to_json(nlohmann::json& j, const Vector3d& v) {
  j = nlohmann::json::array({v.x(), v.y(), v.z()});
}
static void from_json(const nlohmann::json& j, Vector3d& v) {
  v = {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}
}  // namespace Eigen

namespace sp {

static void to_json(json& j, const Pendulum& p) { j = {{"length", p.length}, {"damping", p.damping}}; }
static void from_json(const json& j, Pendulum& p) {
  p.length = j.at("length");
  p.damping = j.at("damping");
}

static void to_json(json& j, const Part& p) {
  j = {{"name", p.name},       {"outline", p.outline},         {"mesh", p.mesh},
       {"mesh_sha256", p.meshHash}, {"texture", p.texture}, {"texture_sha256", p.textureHash},
       {"draw_order", p.drawOrder}};
  if (p.fromImage) j["image_rect"] = json::array({json(p.imageMin), json(p.imageMax)});
}
static void from_json(const json& j, Part& p) {
  p.name = j.at("name");
  p.outline = j.at("outline").get<Polygon>();
  p.mesh = j.at("mesh");
  p.meshHash = j.at("mesh_sha256");
  p.texture = j.at("texture");
  p.textureHash = j.at("texture_sha256");
  p.drawOrder = j.at("draw_order");
  p.fromImage = j.contains("image_rect");
  if (p.fromImage) {
    p.imageMin = j.at("image_rect").at(0).get<Eigen::Vector2d>();
    p.imageMax = j.at("image_rect").at(1).get<Eigen::Vector2d>();
  }
}

static void to_json(json& j, const Joint& v) {
  j = {{"id", v.id},           {"name", v.name},         {"parent", v.parent},
       {"pivot", v.pivot},     {"min_angle", v.minAngle}, {"max_angle", v.maxAngle},
       {"rest", v.rest},       {"part", v.part}};
  j["pendulum"] = v.pendulum ? json(*v.pendulum) : json(nullptr);
}
static void from_json(const json& j, Joint& v) {
  v.id = j.at("id");
  v.name = j.at("name");
  v.parent = j.at("parent");
  v.pivot = j.at("pivot").get<Eigen::Vector2d>();
  v.minAngle = j.at("min_angle");
  v.maxAngle = j.at("max_angle");
  v.rest = j.at("rest");
  v.part = j.at("part").get<Part>();
  if (!j.at("pendulum").is_null()) v.pendulum = j.at("pendulum").get<Pendulum>();
}

static void to_json(json& j, const Rod& r) { j = {{"joint", r.joint}, {"attach", r.attach}}; }
static void from_json(const json& j, Rod& r) {
  r.joint = j.at("joint");
  r.attach = j.at("attach").get<Eigen::Vector2d>();
}

static void to_json(json& j, const FootContact& c) {
  j = {{"friction", c.friction}, {"min_swing", c.minSwing}, {"landing", c.landing}};
}
static void from_json(const json& j, FootContact& c) {
  c.friction = j.at("friction");
  c.minSwing = j.at("min_swing");
  c.landing = j.at("landing");
}

static void to_json(json& j, const ExtraPart& e) {
  j = {{"joint", e.joint}, {"at", e.at}, {"angle", e.angle}, {"min_angle", e.minAngle},
       {"max_angle", e.maxAngle}, {"pendulum", e.pendulum}, {"part", e.part}};
}
static void from_json(const json& j, ExtraPart& e) {
  e.joint = j.at("joint");
  e.at = j.at("at").get<Eigen::Vector2d>();
  e.angle = j.at("angle");
  e.minAngle = j.at("min_angle");
  e.maxAngle = j.at("max_angle");
  e.pendulum = j.at("pendulum").get<Pendulum>();
  e.part = j.at("part").get<Part>();
}

static void to_json(json& j, const Puppet& p) {
  j = {{"name", p.name}, {"file", p.file}, {"joints", p.joints}, {"rods", p.rods}, {"contact", p.contact}};
  // Only puppets that have them carry the keys (a puppet without keeps its scene.json bytes).
  if (!p.props.empty()) j["props"] = p.props;
  if (!p.dangling.empty()) j["dangling"] = p.dangling;
}
static void from_json(const json& j, Puppet& p) {
  p.name = j.at("name");
  p.file = j.at("file");
  p.joints = j.at("joints").get<std::vector<Joint>>();
  p.rods = j.at("rods").get<std::vector<Rod>>();
  p.contact = j.at("contact").get<FootContact>();
  if (j.contains("props")) p.props = j.at("props").get<std::vector<ExtraPart>>();
  if (j.contains("dangling")) p.dangling = j.at("dangling").get<std::vector<ExtraPart>>();
}

static void to_json(json& j, const KeyFrame& k) {
  j = {{"t", k.time}};
  json q = json::object();
  for (int i = 0; i < kDof; ++i)
    if (k.q[static_cast<size_t>(i)]) q[configEntryName(i)] = *k.q[static_cast<size_t>(i)];
  j["q"] = q;
  if (!k.facing.empty()) j["facing"] = k.facing;
  if (!k.stance.empty()) j["stance"] = k.stance;
}
static void from_json(const json& j, KeyFrame& k) {
  k.time = j.at("t");
  const json& q = j.at("q");
  for (int i = 0; i < kDof; ++i) {
    auto it = q.find(configEntryName(i));
    if (it != q.end()) k.q[static_cast<size_t>(i)] = it->get<double>();
  }
  k.facing = j.value("facing", std::string());
  k.stance = j.value("stance", std::string());
}

static void to_json(json& j, const SwingGroup& g) {
  json limits = json::array();
  for (auto& [lo, hi] : g.limits) limits.push_back({lo, hi});
  j = {{"name", g.name}, {"joints", g.joints}, {"limits", limits},
       {"start", g.startForward ? "forward" : "back"}};
}
static void from_json(const json& j, SwingGroup& g) {
  g.name = j.at("name");
  g.joints = j.at("joints").get<std::vector<int>>();
  g.limits.clear();
  for (auto& l : j.at("limits")) g.limits.emplace_back(l.at(0).get<double>(), l.at(1).get<double>());
  g.startForward = j.at("start") == "forward";
}

static json patternJson(const MotionPattern& p) {
  return {{"enabled", p.enabled}, {"stride", p.stride}, {"groups", p.groups}};
}
static MotionPattern patternFromJson(const json& j) {
  MotionPattern p;
  p.enabled = j.at("enabled");
  p.stride = j.at("stride");
  p.groups = j.at("groups").get<std::vector<SwingGroup>>();
  return p;
}

static void to_json(json& j, const Actor& a) {
  j = {{"name", a.name}, {"layer", a.layer}, {"draw_order", a.drawOrder},
       {"facing", a.facing},    {"stance", a.stance},    {"puppet", a.puppet}, {"keyframes", a.keyframes}};
  if (a.pattern) j["pattern"] = patternJson(*a.pattern);
  if (!a.avoid.empty()) j["avoid"] = a.avoid;
}
static void from_json(const json& j, Actor& a) {
  a.name = j.at("name");
  a.layer = j.at("layer");
  a.drawOrder = j.at("draw_order");
  a.facing = j.value("facing", std::string("auto"));
  a.stance = j.value("stance", std::string("ground"));
  a.puppet = j.at("puppet").get<Puppet>();
  a.keyframes = j.at("keyframes").get<std::vector<KeyFrame>>();
  if (j.contains("pattern")) a.pattern = patternFromJson(j.at("pattern"));
  a.avoid = j.value("avoid", std::vector<std::string>());
}

static void to_json(json& j, const SceneObject& o) {
  j = {{"name", o.name},       {"layer", o.layer},     {"outlines", o.outlines},
       {"mesh", o.mesh},       {"mesh_sha256", o.meshHash}, {"texture", o.texture},
       {"texture_sha256", o.textureHash}, {"colour", o.colour}, {"opacity", o.opacity},
       {"draw_order", o.drawOrder}};
  if (o.fromImage) j["image_rect"] = json::array({json(o.imageMin), json(o.imageMax)});
}
static void from_json(const json& j, SceneObject& o) {
  o.name = j.at("name");
  o.layer = j.at("layer");
  o.outlines = j.at("outlines").get<std::vector<Polygon>>();
  o.mesh = j.at("mesh");
  o.meshHash = j.at("mesh_sha256");
  o.texture = j.at("texture");
  o.textureHash = j.at("texture_sha256");
  o.colour = j.at("colour").get<Eigen::Vector3d>();
  o.opacity = j.at("opacity");
  o.drawOrder = j.at("draw_order");
  o.fromImage = j.contains("image_rect");
  if (o.fromImage) {
    o.imageMin = j.at("image_rect").at(0).get<Eigen::Vector2d>();
    o.imageMax = j.at("image_rect").at(1).get<Eigen::Vector2d>();
  }
}

json sceneJsonValue(const Scene& s) {
  json j;
  j["format"] = "shadowplay-scene/1";
  j["name"] = s.name;
  j["file"] = s.file;
  j["screen"] = {{"size", s.screen.size}, {"resolution", {s.screen.width, s.screen.height}},
                 {"fps", s.screen.fps}};
  j["lantern"] = {{"position", s.lantern.position}, {"distance", s.lantern.distance},
                  {"size", s.lantern.size}, {"colour", s.lantern.colour},
                  {"flicker", s.lantern.flicker}};
  json layers = json::array();
  for (auto& l : s.layers) layers.push_back({{"name", l.name}, {"depth", l.depth}});
  j["layers"] = layers;
  j["objects"] = s.objects;
  j["actors"] = s.actors;
  j["pattern"] = patternJson(s.pattern);
  j["planner"] = {{"seed", s.planner.seed}, {"step", s.planner.step},
                  {"iterations", s.planner.iterations}, {"restarts", s.planner.restarts}};
  j["timing"] = {{"easing", s.timing.easing}};
  j["render"] = {{"rods", s.render.rods}, {"weave", s.render.weave},
                 {"vignette", s.render.vignette}, {"png_compression", s.render.pngCompression}};
  j["video"] = {{"quality", s.video.quality}, {"format", s.video.format}, {"captions", s.video.captions}};
  json audio = json::array();
  for (auto& c : s.audio)
    audio.push_back({{"file", c.file}, {"file_sha256", c.fileHash}, {"start", c.start}, {"gain", c.gain},
                     {"fade_in", c.fadeIn}, {"fade_out", c.fadeOut}});
  j["audio"] = audio;
  json captions = json::array();
  for (auto& c : s.captions) captions.push_back({{"t", c.start}, {"until", c.end}, {"text", c.text}});
  j["captions"] = captions;
  return j;
}

std::string sceneToJson(const Scene& scene) { return sceneJsonValue(scene).dump(1) + "\n"; }

std::string sceneJsonWithout(const std::string& sceneJson, const std::vector<std::string>& sections) {
  nlohmann::json j = nlohmann::json::parse(sceneJson, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return sceneJson;
  for (auto& section : sections) j.erase(section);
  return j.dump();
}

StatusOr<Scene> sceneFromJson(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) return Status::ioError("scene.json is not valid JSON");
  try {
    if (j.at("format") != "shadowplay-scene/1") return Status::ioError("scene.json has an unknown format");
    Scene s;
    s.name = j.at("name");
    s.file = j.at("file");
    s.screen.size = j.at("screen").at("size").get<Eigen::Vector2d>();
    s.screen.width = j.at("screen").at("resolution").at(0);
    s.screen.height = j.at("screen").at("resolution").at(1);
    s.screen.fps = j.at("screen").at("fps");
    const json& l = j.at("lantern");
    s.lantern.position = l.at("position").get<Eigen::Vector2d>();
    s.lantern.distance = l.at("distance");
    s.lantern.size = l.at("size");
    s.lantern.colour = l.at("colour").get<Eigen::Vector3d>();
    s.lantern.flicker = l.at("flicker");
    for (auto& layer : j.at("layers")) s.layers.push_back({layer.at("name"), layer.at("depth")});
    s.objects = j.at("objects").get<std::vector<SceneObject>>();
    s.actors = j.at("actors").get<std::vector<Actor>>();
    s.pattern = patternFromJson(j.at("pattern"));
    const json& p = j.at("planner");
    s.planner.seed = p.at("seed");
    s.planner.step = p.at("step");
    s.planner.iterations = p.at("iterations");
    s.planner.restarts = p.at("restarts");
    s.timing.easing = j.at("timing").at("easing");
    const json& r = j.at("render");
    s.render.rods = r.at("rods");
    s.render.weave = r.at("weave");
    s.render.vignette = r.at("vignette");
    s.render.pngCompression = r.at("png_compression");
    s.video.quality = j.at("video").at("quality");
    s.video.format = j.at("video").at("format");
    s.video.captions = j.at("video").value("captions", std::string("track"));
    for (auto& c : j.value("audio", json::array())) {
      AudioClip clip;
      clip.file = c.at("file").get<std::string>();
      clip.fileHash = c.at("file_sha256").get<std::string>();
      clip.start = c.at("start").get<double>();
      clip.gain = c.at("gain").get<double>();
      clip.fadeIn = c.at("fade_in").get<double>();
      clip.fadeOut = c.at("fade_out").get<double>();
      s.audio.push_back(clip);
    }
    for (auto& c : j.value("captions", json::array())) {
      Caption caption;
      caption.start = c.at("t").get<double>();
      caption.end = c.at("until").get<double>();
      caption.text = c.at("text").get<std::string>();
      s.captions.push_back(caption);
    }
    return s;
  } catch (const json::exception& e) {
    return Status::ioError(std::string("scene.json is damaged: ") + e.what());
  }
}

}  // namespace sp
