#include "stages/parse/scene_parser.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "formats/audio_file.h"
#include "pipeline/hash.h"
#include "pipeline/input_limits.h"
#include "stages/parse/asset_check.h"
#include "stages/parse/outline_check.h"
#include "stages/parse/puppet_parser.h"
#include "stages/parse/yaml_reader.h"

namespace sp {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string listNames(const std::vector<std::string>& names) {
  std::string out;
  for (auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

Status parseScreen(const YamlMap& top, Scene& scene) {
  if (!top.has("screen")) return top.missing("screen");
  YamlMap m(top.node("screen"), top.source(), "screen", {"size", "resolution", "fps"});
  SP_RETURN_IF_ERROR(m.status());
  SP_RETURN_IF_ERROR(m.vec2("size", scene.screen.size, Range{0, 1000, "m", true}));
  Eigen::Vector2d res;
  SP_RETURN_IF_ERROR(m.vec2("resolution", res, Range{16, 8192, "px"}, Eigen::Vector2d(1280, 720)));
  if (res[0] != std::floor(res[0]) || res[1] != std::floor(res[1]))
    return top.source().error(m.node("resolution"), "screen.resolution must be whole pixels");
  if (static_cast<long>(res[0]) % 2 || static_cast<long>(res[1]) % 2)
    return top.source().error(m.node("resolution"),
                              "screen.resolution must be even in both directions (H.264 yuv420p needs it)");
  scene.screen.width = static_cast<int>(res[0]);
  scene.screen.height = static_cast<int>(res[1]);
  SP_RETURN_IF_ERROR(m.number("fps", scene.screen.fps, Range{1, 120, "frames/s"}, 25.0));
  return Status::ok();
}

Status parseColour(const YamlMap& m, const std::string& key, Eigen::Vector3d& out, Eigen::Vector3d fallback) {
  if (!m.has(key)) {
    out = fallback;
    return Status::ok();
  }
  YAML::Node n = m.node(key);
  if (!n.IsSequence() || n.size() != 3)
    return m.source().error(n, m.pathOf(key) + " must be a list of three numbers [r, g, b] from 0 to 1");
  for (size_t i = 0; i < 3; ++i)
    SP_RETURN_IF_ERROR(readNumber(n[i], m.source(), m.pathOf(key) + "[" + std::to_string(i) + "]", Range{0, 1, ""},
                                  out[static_cast<long>(i)]));
  return Status::ok();
}

Status parseLantern(const YamlMap& top, Scene& scene) {
  if (!top.has("lantern")) return top.missing("lantern");
  YamlMap m(top.node("lantern"), top.source(), "lantern", {"position", "distance", "size", "colour", "flicker"});
  SP_RETURN_IF_ERROR(m.status());
  Lantern& l = scene.lantern;
  SP_RETURN_IF_ERROR(m.vec2("position", l.position, Range{-1000, 1000, "m"}));
  SP_RETURN_IF_ERROR(m.number("distance", l.distance, Range{0, 1000, "m", true}));
  SP_RETURN_IF_ERROR(m.number("size", l.size, Range{0, 100, "m"}, 0.1));
  SP_RETURN_IF_ERROR(parseColour(m, "colour", l.colour, {1.0, 0.78, 0.48}));
  SP_RETURN_IF_ERROR(m.number("flicker", l.flicker, Range{0, 1, ""}, 0.05));
  return Status::ok();
}

Status parseLayers(const YamlMap& top, Scene& scene) {
  if (!top.has("layers")) return top.missing("layers");
  YAML::Node list = top.node("layers");
  const YamlSource& src = top.source();
  if (!list.IsSequence() || list.size() == 0) return src.error(list, "'layers' must be a non-empty list");
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap m(list[i], src, "layers[" + std::to_string(i) + "]", {"name", "depth"});
    SP_RETURN_IF_ERROR(m.status());
    Layer layer;
    SP_RETURN_IF_ERROR(m.string("name", layer.name));
    SP_RETURN_IF_ERROR(m.number("depth", layer.depth, Range{0, 1000, "m"}));
    if (scene.findLayer(layer.name)) return src.error(m.node("name"), "layer '" + layer.name + "' is defined twice");
    if (layer.depth >= scene.lantern.distance)
      return src.error(m.node("depth"), "layer '" + layer.name + "' at depth " + num(layer.depth) +
                                            " m is not between the screen and the lantern (lantern.distance is " +
                                            num(scene.lantern.distance) + " m)");
    scene.layers.push_back(layer);
  }
  return Status::ok();
}

Status checkLayer(const YamlMap& m, const Scene& scene, const std::string& layer) {
  if (scene.findLayer(layer)) return Status::ok();
  std::vector<std::string> names;
  for (auto& l : scene.layers) names.push_back(l.name);
  return m.source().error(m.node("layer"), "layer '" + layer + "' does not exist" + didYouMean(layer, names) +
                                               " (layers: " + listNames(names) + ")");
}

Status parseObjects(const YamlMap& top, Scene& scene, FileSystem& fs, ParseDeps& deps) {
  if (!top.has("objects")) return Status::ok();
  YAML::Node list = top.node("objects");
  const YamlSource& src = top.source();
  if (!list.IsSequence()) return src.error(list, "'objects' must be a list");
  std::set<std::string> names;
  std::uint64_t outlinePoints = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap m(list[i], src, "objects[" + std::to_string(i) + "]",
              {"name", "layer", "polygon", "polygons", "mesh", "image", "pixels_per_metre", "position", "scale",
               "texture", "colour", "opacity", "draw_order"});
    SP_RETURN_IF_ERROR(m.status());
    SceneObject o;
    SP_RETURN_IF_ERROR(m.string("name", o.name));
    if (!names.insert(o.name).second) return src.error(m.node("name"), "object '" + o.name + "' is defined twice");
    SP_RETURN_IF_ERROR(m.string("layer", o.layer));
    SP_RETURN_IF_ERROR(checkLayer(m, scene, o.layer));
    int shapes = m.has("polygon") + m.has("polygons") + m.has("mesh") + m.has("image");
    if (shapes != 1)
      return src.error(m.self(),
                       "object '" + o.name + "' needs exactly one of 'polygon', 'polygons', 'mesh' or 'image'");
    // Reads one outline, counting the scene's outline points against their limit.
    auto addOutline = [&](const YAML::Node& node, const std::string& what) -> Status {
      if (node.IsSequence() && outlinePoints + node.size() > kMaxOutlinePoints)
        return src.error(node, what + " brings the scene's outlines to " + std::to_string(outlinePoints + node.size()) +
                                   " points; the limit is " + std::to_string(kMaxOutlinePoints) +
                                   " (see docs/scene-format.md, Limits)");
      Polygon p;
      SP_RETURN_IF_ERROR(readPolygon(node, src, what, p));
      outlinePoints += p.size();
      o.outlines.push_back(p);
      return Status::ok();
    };
    if (m.has("polygon")) {
      SP_RETURN_IF_ERROR(addOutline(m.node("polygon"), m.pathOf("polygon")));
    } else if (m.has("polygons")) {
      YAML::Node ps = m.node("polygons");
      if (!ps.IsSequence() || ps.size() == 0) return src.error(ps, m.pathOf("polygons") + " must be a list of polygons");
      for (size_t k = 0; k < ps.size(); ++k)
        SP_RETURN_IF_ERROR(addOutline(ps[k], m.pathOf("polygons") + "[" + std::to_string(k) + "]"));
    } else if (m.has("image")) {
      if (m.has("texture"))
        return src.error(m.node("texture"), "'texture' cannot go with 'image': the image is the object's texture");
      auto traced = readTracedImage(m, src.file, fs, deps, o.texture, o.textureHash);
      if (!traced.isOk()) return traced.status();
      double ppm = 0;
      Eigen::Vector2d position;
      SP_RETURN_IF_ERROR(m.number("pixels_per_metre", ppm, Range{0, 1e7, "px/m", true}));
      if (!m.has("position")) return m.missing("position");
      SP_RETURN_IF_ERROR(m.vec2("position", position, Range{-1000, 1000, "m"}));
      // `position` is the world position of the image's bottom-left corner; image rows run down.
      auto toWorld = [&](const Eigen::Vector2d& px) {
        return Eigen::Vector2d(position.x() + px.x() / ppm, position.y() + (traced->height - px.y()) / ppm);
      };
      for (const ImagePiece& piece : traced->pieces) {
        Polygon p;
        for (const Eigen::Vector2d& q : piece.contour) p.push_back(toWorld(q));
        std::string problem = outlineProblem(p);
        if (!problem.empty())
          return src.error(m.node("image"), "the outline traced from image '" + o.texture + "' around pixel (" +
                                                std::to_string(piece.lo.x()) + ", " + std::to_string(piece.lo.y()) +
                                                ") " + problem + "; thicken the cut-out there");
        outlinePoints += p.size();
        if (outlinePoints > kMaxOutlinePoints)
          return src.error(m.node("image"), "the outlines traced from image '" + o.texture + "' bring the scene's "
                                            "outlines to " + std::to_string(outlinePoints) + " points; the limit is " +
                                            std::to_string(kMaxOutlinePoints) + " (see docs/scene-format.md, Limits)");
        o.outlines.push_back(p);
      }
      o.fromImage = true;
      o.imageMin = toWorld({0.0, static_cast<double>(traced->height)});
      o.imageMax = toWorld({static_cast<double>(traced->width), 0.0});
    } else {
      std::string relative;
      SP_RETURN_IF_ERROR(m.string("mesh", relative));
      o.mesh = resolveRelative(src.file, relative);
      auto bytes = readInputFile(fs, "mesh", relative, o.mesh, kMaxMeshFileBytes);
      if (!bytes.isOk()) return src.error(m.node("mesh"), bytes.status().message());
      auto triangles = deps.assets().meshTriangles(*bytes, o.mesh, false);
      if (!triangles.isOk()) return src.error(m.node("mesh"), triangles.status().message());
      deps.files.push_back(o.mesh);
      o.meshHash = sha256Hex(*bytes);
      Eigen::Vector2d position;
      double scale = 1;
      SP_RETURN_IF_ERROR(m.vec2("position", position, Range{-1000, 1000, "m"}, Eigen::Vector2d(0, 0)));
      SP_RETURN_IF_ERROR(m.number("scale", scale, Range{0, 1000, "", true}, 1.0));
      for (auto& tri : *triangles) {
        Polygon p;
        for (auto& v : tri) p.push_back(position + scale * v);
        o.outlines.push_back(p);
      }
    }
    if (!m.has("mesh") && !m.has("image") && (m.has("position") || m.has("scale")))
      return src.error(m.node(m.has("position") ? "position" : "scale"),
                       "'position' and 'scale' apply only to an object given by 'mesh' or 'image'");
    if (m.has("image") && m.has("scale"))
      return src.error(m.node("scale"), "an image object is sized by 'pixels_per_metre', not 'scale'");
    if (!m.has("image") && m.has("pixels_per_metre"))
      return src.error(m.node("pixels_per_metre"), "'pixels_per_metre' applies only to an object given by 'image'");
    if (m.has("texture")) {
      std::string relative;
      SP_RETURN_IF_ERROR(m.string("texture", relative));
      o.texture = resolveRelative(src.file, relative);
      auto bytes = readInputFile(fs, "texture", relative, o.texture, kMaxImageFileBytes);
      if (!bytes.isOk()) return src.error(m.node("texture"), bytes.status().message());
      Status ok = deps.assets().texture(*bytes, o.texture, false);
      if (!ok.isOk()) return src.error(m.node("texture"), ok.message());
      deps.files.push_back(o.texture);
      o.textureHash = sha256Hex(*bytes);
    }
    SP_RETURN_IF_ERROR(parseColour(m, "colour", o.colour, {0.35, 0.2, 0.1}));
    SP_RETURN_IF_ERROR(m.number("opacity", o.opacity, Range{0, 1, ""}, 1.0));
    long order = 0;
    SP_RETURN_IF_ERROR(m.integer("draw_order", order, Range{-1000, 1000, ""}, 0L));
    o.drawOrder = static_cast<int>(order);
    scene.objects.push_back(o);
  }
  return Status::ok();
}

std::vector<std::string> keyframeKeys() {
  std::vector<std::string> keys{"t", "facing", "stance"};
  for (int i = 0; i < kDof; ++i) keys.push_back(configEntryName(i));
  return keys;
}

Status parseKeyframes(const YamlMap& am, const Scene& scene, Actor& actor) {
  const YamlSource& src = am.source();
  if (!am.has("keyframes")) return am.missing("keyframes");
  YAML::Node list = am.node("keyframes");
  if (!list.IsSequence() || list.size() < 2)
    return src.error(list, am.pathOf("keyframes") + " must be a list of at least two key frames (start and goal)");
  for (size_t i = 0; i < list.size(); ++i) {
    std::string path = am.pathOf("keyframes") + "[" + std::to_string(i) + "]";
    YamlMap m(list[i], src, path, keyframeKeys());
    SP_RETURN_IF_ERROR(m.status());
    KeyFrame k;
    k.where = src.locate(list[i]).str();
    SP_RETURN_IF_ERROR(m.number("t", k.time, Range{0, 1e300, "s"}));
    if (m.has("facing")) SP_RETURN_IF_ERROR(m.choice("facing", k.facing, {"auto", "left", "right"}));
    if (m.has("stance")) SP_RETURN_IF_ERROR(m.choice("stance", k.stance, {"ground", "free"}));
    std::string label = "key frame " + std::to_string(i + 1) + " (t = " + num(k.time) + " s)";
    if (k.time > kMaxFilmSeconds)
      return src.error(m.node("t"), label + " makes the film " + num(k.time / 3600) + " hours long; the limit is " +
                                        num(kMaxFilmSeconds / 3600) + " hours (see docs/scene-format.md, Limits)");
    if (k.time * scene.screen.fps > static_cast<double>(kMaxFilmFrames))
      return src.error(m.node("t"), label + " makes the film " + num(std::ceil(k.time * scene.screen.fps)) +
                                        " frames long at " + num(scene.screen.fps) + " frames/s; the limit is " +
                                        std::to_string(kMaxFilmFrames) + " frames (see docs/scene-format.md, Limits)");
    if (!actor.keyframes.empty() && k.time <= actor.keyframes.back().time)
      return src.error(m.node("t"), label + " must come after the key frame before it (t = " +
                                        num(actor.keyframes.back().time) + " s)");
    for (int q = 0; q < kDof; ++q) {
      std::string key = configEntryName(q);
      if (!m.has(key)) continue;
      double v = 0;
      SP_RETURN_IF_ERROR(readNumber(m.node(key), src, path + "." + key, Range{}, v));
      if (q == 0 || q == 1) {
        double extent = scene.screen.size[q];
        if (v < 0 || v > extent)
          return src.error(m.node(key), label + " puts the pelvis outside the screen: " + key + " = " + num(v) +
                                            " m, but the screen spans 0 to " + num(extent) + " m in " + key);
        k.q[static_cast<size_t>(q)] = v;
        continue;
      }
      int jointId = q == 2 ? 1 : q - 1;
      const Joint& joint = actor.puppet.joint(jointId);
      double lo = joint.minAngle / kDegToRad, hi = joint.maxAngle / kDegToRad;
      if (v < lo - 1e-9 || v > hi + 1e-9)
        return src.error(m.node(key), label + ": " + key + " = " + num(v) + " deg is outside the limits of joint " +
                                          std::to_string(jointId) + " '" + joint.name + "' [" + num(lo) + ", " +
                                          num(hi) + "] deg");
      k.q[static_cast<size_t>(q)] = v * kDegToRad;
    }
    if (i == 0) {
      for (const char* key : {"x", "y"})
        if (!m.has(key)) return m.missing(key);
      // The start must be a full configuration: left-out joints take the puppet's rest pose.
      for (auto& joint : actor.puppet.joints) {
        auto& slot = k.q[static_cast<size_t>(configIndexOfJoint(joint.id))];
        if (!slot) slot = joint.rest;
      }
    }
    actor.keyframes.push_back(k);
  }
  return Status::ok();
}

Status parsePatternNode(const YAML::Node& node, const YamlSource& src, const std::string& path, const Puppet& puppet,
                        MotionPattern& p);

const std::vector<std::string> kActorKeys{"name",      "puppet",  "layer", "draw_order", "facing",
                                          "stance",    "keyframes", "pattern", "avoid"};

// An actor's `avoid`: names of other actors, each written once.
Status parseAvoid(const YamlMap& m, const Scene& scene, Actor& actor) {
  if (!m.has("avoid")) return Status::ok();
  const YamlSource& src = m.source();
  YAML::Node list = m.node("avoid");
  if (!list.IsSequence()) return src.error(list, m.pathOf("avoid") + " must be a list of actor names, e.g. [lady]");
  std::vector<std::string> names;
  for (const Actor& other : scene.actors) names.push_back(other.name);
  for (size_t k = 0; k < list.size(); ++k) {
    const YAML::Node entry = list[k];
    if (!entry.IsScalar()) return src.error(entry, m.pathOf("avoid") + "[" + std::to_string(k) + "] must be an actor's name");
    const std::string name = entry.Scalar();
    if (name == actor.name) return src.error(entry, "actor '" + actor.name + "' cannot avoid itself");
    if (std::find(names.begin(), names.end(), name) == names.end())
      return src.error(entry, "actor '" + actor.name + "' avoids '" + name + "', which is not an actor of the scene" +
                                  didYouMean(name, names));
    if (std::find(actor.avoid.begin(), actor.avoid.end(), name) != actor.avoid.end())
      return src.error(entry, "actor '" + actor.name + "' names '" + name + "' twice in avoid");
    actor.avoid.push_back(name);
    actor.avoidWhere.push_back(src.locate(entry).str());
  }
  return Status::ok();
}

// Avoidance is prioritised planning: an actor is planned after those it avoids, so `avoid` may
// not go round in a circle.
Status checkAvoidOrder(const YAML::Node& list, const YamlSource& src, const Scene& scene) {
  std::map<std::string, size_t> byName;
  for (size_t i = 0; i < scene.actors.size(); ++i) byName[scene.actors[i].name] = i;
  std::map<std::string, int> state;  // 0 unseen, 1 on the path, 2 done
  std::vector<std::string> path;
  std::function<Status(const Actor&)> visit = [&](const Actor& a) -> Status {
    state[a.name] = 1;
    path.push_back(a.name);
    for (size_t k = 0; k < a.avoid.size(); ++k) {
      const std::string& next = a.avoid[k];
      if (state[next] == 1) {
        std::string circle;
        for (auto it = std::find(path.begin(), path.end(), next); it != path.end(); ++it) circle += *it + " -> ";
        return src.error(list[byName[a.name]]["avoid"][k],
                         "'avoid' goes round in a circle (" + circle + next +
                             "): an actor is planned after the actors it avoids, so one of them must not avoid the "
                             "other; remove one of these entries");
      }
      if (state[next] == 0) SP_RETURN_IF_ERROR(visit(scene.actors[byName[next]]));
    }
    path.pop_back();
    state[a.name] = 2;
    return Status::ok();
  };
  for (const Actor& a : scene.actors)
    if (state[a.name] == 0) SP_RETURN_IF_ERROR(visit(a));
  return Status::ok();
}

Status parseActors(const YamlMap& top, Scene& scene, FileSystem& fs, ParseDeps& deps) {
  if (!top.has("actors")) return top.missing("actors");
  YAML::Node list = top.node("actors");
  const YamlSource& src = top.source();
  if (!list.IsSequence() || list.size() == 0) return src.error(list, "'actors' must be a non-empty list");
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap m(list[i], src, "actors[" + std::to_string(i) + "]", kActorKeys);
    SP_RETURN_IF_ERROR(m.status());
    Actor a;
    a.where = src.locate(list[i]).str();
    SP_RETURN_IF_ERROR(m.string("name", a.name));
    for (auto& other : scene.actors)
      if (other.name == a.name) return src.error(m.node("name"), "actor '" + a.name + "' is defined twice");
    SP_RETURN_IF_ERROR(m.string("layer", a.layer));
    SP_RETURN_IF_ERROR(checkLayer(m, scene, a.layer));
    long order = 0;
    SP_RETURN_IF_ERROR(m.integer("draw_order", order, Range{-1000, 1000, ""}, 0L));
    a.drawOrder = static_cast<int>(order);
    SP_RETURN_IF_ERROR(m.choice("facing", a.facing, {"auto", "left", "right"}, std::string("auto")));
    SP_RETURN_IF_ERROR(m.choice("stance", a.stance, {"ground", "free"}, std::string("ground")));
    std::string relative;
    SP_RETURN_IF_ERROR(m.string("puppet", relative));
    std::string path = resolveRelative(src.file, relative);
    if (!fs.exists(path))
      return src.error(m.node("puppet"), "puppet file '" + relative + "' not found (looked for " + path + ")");
    auto puppet = deps.loadPuppet(fs, path);
    // A file that cannot be read is this line's fault; an error inside the puppet file is located there.
    if (!puppet.isOk() && puppet.status().code() == StatusCode::kIoError)
      return src.error(m.node("puppet"), "puppet file '" + relative + "' cannot be read: " +
                                             readErrorReason(puppet.status(), path));
    if (!puppet.isOk()) return puppet.status();
    a.puppet = std::move(*puppet);
    SP_RETURN_IF_ERROR(parseKeyframes(m, scene, a));
    if (m.has("pattern")) {
      a.pattern = MotionPattern{};
      SP_RETURN_IF_ERROR(parsePatternNode(m.node("pattern"), src, m.pathOf("pattern"), a.puppet, *a.pattern));
    }
    scene.actors.push_back(std::move(a));
  }
  for (size_t i = 0; i < list.size(); ++i)
    SP_RETURN_IF_ERROR(parseAvoid(YamlMap(list[i], src, "actors[" + std::to_string(i) + "]", kActorKeys), scene,
                                  scene.actors[i]));
  return checkAvoidOrder(list, src, scene);
}

// A `pattern` mapping at `node` (named `path` in messages), its limits checked against `puppet`.
Status parsePatternNode(const YAML::Node& node, const YamlSource& src, const std::string& path, const Puppet& puppet,
                        MotionPattern& p) {
  YamlMap m(node, src, path, {"enabled", "stride", "groups"});
  SP_RETURN_IF_ERROR(m.status());
  SP_RETURN_IF_ERROR(m.boolean("enabled", p.enabled, true));
  SP_RETURN_IF_ERROR(m.number("stride", p.stride, Range{0, 100, "m", true}));
  if (!m.has("groups")) return m.missing("groups");
  YAML::Node groups = m.node("groups");
  if (!groups.IsSequence() || groups.size() == 0) return src.error(groups, path + ".groups must be a non-empty list");
  std::set<int> used;
  for (size_t i = 0; i < groups.size(); ++i) {
    std::string gpath = path + ".groups[" + std::to_string(i) + "]";
    YamlMap g(groups[i], src, gpath, {"name", "joints", "limits", "start"});
    SP_RETURN_IF_ERROR(g.status());
    SwingGroup group;
    SP_RETURN_IF_ERROR(g.string("name", group.name));
    if (!g.has("joints")) return g.missing("joints");
    if (!g.has("limits")) return g.missing("limits");
    YAML::Node joints = g.node("joints"), limits = g.node("limits");
    if (!joints.IsSequence() || joints.size() == 0) return src.error(joints, gpath + ".joints must be a list of joint ids");
    if (!limits.IsSequence() || limits.size() != joints.size())
      return src.error(limits, gpath + ".limits must hold one [min, max] per joint (" + std::to_string(joints.size()) + ")");
    for (size_t k = 0; k < joints.size(); ++k) {
      double id = 0;
      SP_RETURN_IF_ERROR(readNumber(joints[k], src, gpath + ".joints[" + std::to_string(k) + "]", Range{2, 10, ""}, id));
      int jointId = static_cast<int>(id);
      if (id != jointId) return src.error(joints[k], "joint ids are whole numbers");
      if (!used.insert(jointId).second) return src.error(joints[k], "joint " + std::to_string(jointId) + " is in two swing groups");
      Eigen::Vector2d lim;
      SP_RETURN_IF_ERROR(readVec2(limits[k], src, gpath + ".limits[" + std::to_string(k) + "]", Range{-180, 180, "deg"}, lim));
      const Joint& joint = puppet.joint(jointId);
      if (lim[0] >= lim[1]) return src.error(limits[k], "swing limits must be [min, max] with min < max");
      if (lim[0] * kDegToRad < joint.minAngle - 1e-9 || lim[1] * kDegToRad > joint.maxAngle + 1e-9)
        return src.error(limits[k], "swing limits [" + num(lim[0]) + ", " + num(lim[1]) + "] deg go beyond joint " +
                                        std::to_string(jointId) + " '" + joint.name + "' limits [" +
                                        num(joint.minAngle / kDegToRad) + ", " + num(joint.maxAngle / kDegToRad) + "] deg");
      group.joints.push_back(jointId);
      group.limits.emplace_back(lim[0] * kDegToRad, lim[1] * kDegToRad);
    }
    std::string start;
    SP_RETURN_IF_ERROR(g.choice("start", start, {"forward", "back"}, std::string("forward")));
    group.startForward = start == "forward";
    p.groups.push_back(group);
  }
  return Status::ok();
}

// The scene's `pattern`: the default of every actor that names none of its own, so its limits
// are checked against each such actor's puppet (the first actor's when every actor has its own).
Status parsePattern(const YamlMap& top, Scene& scene) {
  MotionPattern& p = scene.pattern;
  if (!top.has("pattern")) {
    p.enabled = false;
    return Status::ok();
  }
  std::vector<const Puppet*> users;
  for (const Actor& actor : scene.actors)
    if (!actor.pattern) users.push_back(&actor.puppet);
  if (users.empty()) users.push_back(&scene.actors.front().puppet);
  for (const Puppet* puppet : users) {
    p = MotionPattern{};
    SP_RETURN_IF_ERROR(parsePatternNode(top.node("pattern"), top.source(), "pattern", *puppet, p));
  }
  return Status::ok();
}

Status parseSettings(const YamlMap& top, Scene& scene) {
  const YamlSource& src = top.source();
  if (top.has("planner")) {
    YamlMap m(top.node("planner"), src, "planner", {"seed", "step", "iterations", "restarts"});
    SP_RETURN_IF_ERROR(m.status());
    long seed = 1, iterations = 20000, restarts = 4;
    SP_RETURN_IF_ERROR(m.integer("seed", seed, Range{0, 4294967295.0, ""}, 1L));
    SP_RETURN_IF_ERROR(m.number("step", scene.planner.step, Range{0, 10, "", true}, 0.05));
    SP_RETURN_IF_ERROR(m.integer("iterations", iterations, Range{1, 1e9, "iterations"}, 20000L));
    SP_RETURN_IF_ERROR(m.integer("restarts", restarts, Range{1, 1000, ""}, 4L));
    scene.planner.seed = static_cast<unsigned long long>(seed);
    scene.planner.iterations = iterations;
    scene.planner.restarts = static_cast<int>(restarts);
  }
  if (top.has("timing")) {
    YamlMap m(top.node("timing"), src, "timing", {"easing"});
    SP_RETURN_IF_ERROR(m.status());
    SP_RETURN_IF_ERROR(m.choice("easing", scene.timing.easing, {"walk", "ease", "linear"}, std::string("walk")));
  }
  if (top.has("render")) {
    YamlMap m(top.node("render"), src, "render", {"rods", "weave", "vignette", "png_compression"});
    SP_RETURN_IF_ERROR(m.status());
    SP_RETURN_IF_ERROR(m.boolean("rods", scene.render.rods, true));
    SP_RETURN_IF_ERROR(m.number("weave", scene.render.weave, Range{0, 1, ""}, 0.15));
    SP_RETURN_IF_ERROR(m.number("vignette", scene.render.vignette, Range{0, 1, ""}, 0.6));
    long level = 1;
    SP_RETURN_IF_ERROR(m.integer("png_compression", level, Range{0, 9, ""}, 1L));
    scene.render.pngCompression = static_cast<int>(level);
  }
  if (top.has("video")) {
    YamlMap m(top.node("video"), src, "video", {"quality", "format", "captions"});
    SP_RETURN_IF_ERROR(m.status());
    long quality = 90;
    SP_RETURN_IF_ERROR(m.integer("quality", quality, Range{1, 100, ""}, 90L));
    scene.video.quality = static_cast<int>(quality);
    SP_RETURN_IF_ERROR(m.choice("format", scene.video.format, {"mp4", "png"}, std::string("mp4")));
    SP_RETURN_IF_ERROR(m.choice("captions", scene.video.captions, {"track", "burn", "none"}, std::string("track")));
  }
  return Status::ok();
}

Status parseAudio(const YamlMap& top, Scene& scene, FileSystem& fs, ParseDeps& deps) {
  if (!top.has("audio")) return Status::ok();
  YAML::Node list = top.node("audio");
  const YamlSource& src = top.source();
  if (!list.IsSequence()) return src.error(list, "'audio' must be a list of clips {file, start, gain, fade_in, fade_out}");
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap m(list[i], src, "audio[" + std::to_string(i) + "]", {"file", "start", "gain", "fade_in", "fade_out"});
    SP_RETURN_IF_ERROR(m.status());
    AudioClip clip;
    std::string relative;
    SP_RETURN_IF_ERROR(m.string("file", relative));
    clip.file = resolveRelative(src.file, relative);
    if (!isKnownAudioExtension(relative))
      return src.error(m.node("file"), "audio file '" + relative +
                                           "' is of an unknown format (shadowplay reads .wav, .flac, .ogg, .opus and .mp3)");
    auto bytes = fs.readFile(clip.file);
    if (!bytes.isOk())
      return src.error(m.node("file"), "audio file '" + relative + "' not found (looked for " + clip.file + ")");
    auto length = deps.assets().audioSeconds(*bytes);
    if (!length.isOk())
      return src.error(m.node("file"), "audio file '" + relative + "' cannot be used: " + length.status().message());
    deps.files.push_back(clip.file);
    clip.fileHash = sha256Hex(*bytes);
    SP_RETURN_IF_ERROR(m.number("start", clip.start, Range{0, 1e6, "s"}, 0.0));
    SP_RETURN_IF_ERROR(m.number("gain", clip.gain, Range{-120, 24, "dB"}, 0.0));
    SP_RETURN_IF_ERROR(m.number("fade_in", clip.fadeIn, Range{0, 1e6, "s"}, 0.0));
    SP_RETURN_IF_ERROR(m.number("fade_out", clip.fadeOut, Range{0, 1e6, "s"}, 0.0));
    if (clip.fadeIn + clip.fadeOut > *length + 1e-9)
      return src.error(m.node(m.has("fade_out") ? "fade_out" : "fade_in"),
                       "the fades (" + num(clip.fadeIn) + " s in + " + num(clip.fadeOut) + " s out) are longer than '" +
                           relative + "' (" + num(*length) + " s)");
    scene.audio.push_back(clip);
  }
  return Status::ok();
}

Status parseCaptions(const YamlMap& top, Scene& scene) {
  if (!top.has("captions")) return Status::ok();
  YAML::Node list = top.node("captions");
  const YamlSource& src = top.source();
  if (!list.IsSequence()) return src.error(list, "'captions' must be a list of lines {t, until, text}");
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap m(list[i], src, "captions[" + std::to_string(i) + "]", {"t", "until", "text"});
    SP_RETURN_IF_ERROR(m.status());
    Caption c;
    SP_RETURN_IF_ERROR(m.number("t", c.start, Range{0, 1e6, "s"}));
    SP_RETURN_IF_ERROR(m.number("until", c.end, Range{0, 1e6, "s"}));
    SP_RETURN_IF_ERROR(m.string("text", c.text));
    std::string label = "caption " + std::to_string(i + 1) + " (t = " + num(c.start) + " s)";
    if (c.end <= c.start)
      return src.error(m.node("until"), label + " must end after it starts (until = " + num(c.end) + " s)");
    if (c.text.find_first_not_of(" \t\r\n") == std::string::npos)
      return src.error(m.node("text"), label + " has no text");
    if (c.text.find("\n\n") != std::string::npos)
      return src.error(m.node("text"), label + ": the text may not hold an empty line (it ends a WebVTT cue)");
    if (c.text.find("-->") != std::string::npos)
      return src.error(m.node("text"), label + ": the text may not hold '-->' (it ends a WebVTT cue's timing)");
    if (!scene.captions.empty()) {
      const Caption& before = scene.captions.back();
      if (c.start < before.start)
        return src.error(m.node("t"), label + " must come after the caption before it (t = " + num(before.start) + " s)");
      if (c.start < before.end)
        return src.error(m.node("t"), label + " overlaps the caption before it, shown until " + num(before.end) + " s");
    }
    scene.captions.push_back(c);
  }
  return Status::ok();
}

}  // namespace

StatusOr<Scene> parseSceneFile(FileSystem& fs, const std::string& path, ParseDeps& deps) {
  auto text = fs.readFile(path, kMaxYamlFileBytes);
  if (!text.isOk()) return Status::badInput(path + ": error: cannot read the scene file: " + readErrorReason(text.status(), path));
  YamlSource src{path, *text};
  auto root = deps.loadYaml(src);
  if (!root.isOk()) return root.status();
  YamlMap top(*root, src, "",
              {"screen", "lantern", "layers", "objects", "actors", "pattern", "planner", "timing", "render", "video",
               "audio", "captions"});
  SP_RETURN_IF_ERROR(top.status());
  Scene scene;
  scene.name = fileStem(path);
  scene.file = path;
  SP_RETURN_IF_ERROR(parseScreen(top, scene));
  SP_RETURN_IF_ERROR(parseLantern(top, scene));
  SP_RETURN_IF_ERROR(parseLayers(top, scene));
  SP_RETURN_IF_ERROR(parseObjects(top, scene, fs, deps));
  SP_RETURN_IF_ERROR(parseActors(top, scene, fs, deps));
  SP_RETURN_IF_ERROR(parsePattern(top, scene));
  SP_RETURN_IF_ERROR(parseSettings(top, scene));
  SP_RETURN_IF_ERROR(parseAudio(top, scene, fs, deps));
  SP_RETURN_IF_ERROR(parseCaptions(top, scene));
  return scene;
}

}  // namespace sp
