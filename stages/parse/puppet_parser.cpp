#include "stages/parse/puppet_parser.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "pipeline/hash.h"
#include "pipeline/input_limits.h"
#include "stages/parse/asset_check.h"
#include "stages/parse/image_outline.h"
#include "stages/parse/outline_check.h"
#include "stages/parse/yaml_reader.h"

namespace sp {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

std::string formatDegrees(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const char* const kPaperJointNames[] = {"",          "pelvis",       "torso",
                                        "upper arm", "forearm",      "upper arm",
                                        "forearm",   "thigh",        "shin",
                                        "thigh",     "shin"};

// Reads an asset path, checks the file exists and loads, records it and its hash.
Status readAsset(const YamlMap& map, const std::string& key, const std::string& ownerFile, FileSystem& fs,
                 ParseDeps& deps, bool isMesh, std::string& path, std::string& hash) {
  std::string relative;
  SP_RETURN_IF_ERROR(map.string(key, relative));
  path = resolveRelative(ownerFile, relative);
  auto bytes = readInputFile(fs, isMesh ? "mesh" : "texture", relative, path,
                             isMesh ? kMaxMeshFileBytes : kMaxImageFileBytes);
  if (!bytes.isOk()) return map.source().error(map.node(key), bytes.status().message());
  Status loaded = isMesh ? deps.assets().meshTriangles(*bytes, path, true).status()
                         : deps.assets().texture(*bytes, path, true);
  if (!loaded.isOk()) return map.source().error(map.node(key), loaded.message());
  deps.files.push_back(path);
  hash = sha256Hex(*bytes);
  return Status::ok();
}

}  // namespace

AssetDecoder& ParseDeps::assets() {
  static DirectAssetDecoder direct;  // stateless
  return decoder ? *decoder : direct;
}

StatusOr<YAML::Node> ParseDeps::loadYaml(const YamlSource& source) { return yaml ? yaml->load(source) : source.load(); }

StatusOr<Puppet> ParseDeps::loadPuppet(FileSystem& fs, const std::string& path) {
  return puppets ? puppets->load(fs, path, *this) : parsePuppetFile(fs, path, *this);
}

StatusOr<TracedImage> readTracedImage(const YamlMap& map, const std::string& ownerFile, FileSystem& fs,
                                      ParseDeps& deps, std::string& path, std::string& hash) {
  std::string relative;
  SP_RETURN_IF_ERROR(map.string("image", relative));
  path = resolveRelative(ownerFile, relative);
  const YAML::Node& node = map.node("image");
  auto bytes = readInputFile(fs, "image", relative, path, kMaxImageFileBytes);
  if (!bytes.isOk()) return map.source().error(node, bytes.status().message());
  auto traced = deps.assets().tracedImage(*bytes, "image '" + path + "'");
  if (!traced.isOk()) return map.source().error(node, traced.status().message());
  if (traced->pieces.empty())
    return map.source().error(node, "image '" + path + "' is fully transparent: no pixel has alpha >= 0.5, so "
                                    "there is no hide to cut out");
  deps.files.push_back(path);
  hash = sha256Hex(*bytes);
  return traced;
}

namespace {

// A part given as one RGBA image: the outline traced from its alpha, the render mesh the
// rectangle the image covers, placed so that `pivot_px` is the joint's origin.
Status readImagePart(const YamlMap& part, const YamlSource& src, FileSystem& fs, ParseDeps& deps, Part& out) {
  auto image = readTracedImage(part, src.file, fs, deps, out.texture, out.textureHash);
  if (!image.isOk()) return image.status();
  const TracedImage& traced = *image;
  double ppm = 0;
  SP_RETURN_IF_ERROR(part.number("pixels_per_metre", ppm, Range{0, 1e7, "px/m", true}));
  if (!part.has("pivot_px")) return part.missing("pivot_px");
  Eigen::Vector2d pivot;
  SP_RETURN_IF_ERROR(part.vec2("pivot_px", pivot, Range{-1e9, 1e9, "px"}));
  if (pivot.x() < 0 || pivot.y() < 0 || pivot.x() > traced.width || pivot.y() > traced.height) {
    std::ostringstream s;
    s << "pivot_px [" << pivot.x() << ", " << pivot.y() << "] lies outside the image, which is " << traced.width
      << " x " << traced.height << " pixels (x from 0 to " << traced.width << ", y from 0 at the top to "
      << traced.height << ")";
    return src.error(part.node("pivot_px"), s.str());
  }
  if (traced.pieces.size() > 1)
    return src.error(part.node("image"), "image '" + out.texture + "' holds " + describePieces(traced) +
                                             " (alpha >= 0.5); a part is one piece of hide: join them, or "
                                             "erase the stray ones");
  auto toJoint = [&](const Eigen::Vector2d& px) {
    return Eigen::Vector2d((px.x() - pivot.x()) / ppm, (pivot.y() - px.y()) / ppm);
  };
  out.outline.clear();
  for (const Eigen::Vector2d& p : traced.pieces.front().contour) out.outline.push_back(toJoint(p));
  std::string problem = outlineProblem(out.outline);
  if (!problem.empty())
    return src.error(part.node("image"), "the outline traced from image '" + out.texture + "' " + problem +
                                             " (in metres, joint frame); thicken the hide there");
  out.fromImage = true;
  out.imageMin = toJoint({0.0, static_cast<double>(traced.height)});
  out.imageMax = toJoint({static_cast<double>(traced.width), 0.0});
  return Status::ok();
}

// A part in either form (explicit or one image), `defaultName` when it names none.
Status parsePart(const YAML::Node& node, const YamlSource& src, const std::string& path,
                 const std::string& defaultName, FileSystem& fs, ParseDeps& deps, Part& out) {
  YamlMap part(node, src, path,
               {"name", "outline", "mesh", "texture", "image", "pixels_per_metre", "pivot_px", "draw_order"});
  SP_RETURN_IF_ERROR(part.status());
  SP_RETURN_IF_ERROR(part.string("name", out.name, defaultName));
  if (part.has("image")) {
    for (const char* key : {"outline", "mesh", "texture"})
      if (part.has(key))
        return src.error(part.node(key), "'" + std::string(key) +
                                             "' cannot go with 'image': a part is either one image or an "
                                             "outline with a mesh and a texture");
    SP_RETURN_IF_ERROR(readImagePart(part, src, fs, deps, out));
  } else {
    for (const char* key : {"pixels_per_metre", "pivot_px"})
      if (part.has(key))
        return src.error(part.node(key), "'" + std::string(key) + "' applies only to a part given by 'image'");
    if (!part.has("outline")) return part.missing("outline");
    SP_RETURN_IF_ERROR(readPolygon(part.node("outline"), src, part.pathOf("outline"), out.outline));
    SP_RETURN_IF_ERROR(readAsset(part, "mesh", src.file, fs, deps, true, out.mesh, out.meshHash));
    SP_RETURN_IF_ERROR(readAsset(part, "texture", src.file, fs, deps, false, out.texture, out.textureHash));
  }
  long order = 0;
  SP_RETURN_IF_ERROR(part.integer("draw_order", order, Range{-1000, 1000, ""}, 0L));
  out.drawOrder = static_cast<int>(order);
  return Status::ok();
}

// The pendulum of a leg joint or a dangling part: {length, damping}.
Status parsePendulum(const YAML::Node& node, const YamlSource& src, const std::string& path, Pendulum& out) {
  YamlMap pend(node, src, path, {"length", "damping"});
  SP_RETURN_IF_ERROR(pend.status());
  SP_RETURN_IF_ERROR(pend.number("length", out.length, Range{0, 10, "m", true}));
  SP_RETURN_IF_ERROR(pend.number("damping", out.damping, Range{0, 100, "1/s"}, 1.0));
  return Status::ok();
}

Status parseJoint(const YAML::Node& node, const YamlSource& src, const std::string& path, FileSystem& fs,
                  ParseDeps& deps, Joint& joint) {
  YamlMap map(node, src, path, {"id", "name", "parent", "pivot", "limits", "rest", "part", "pendulum"});
  SP_RETURN_IF_ERROR(map.status());
  long id = 0;
  SP_RETURN_IF_ERROR(map.integer("id", id, Range{1, 10, ""}));
  joint.id = static_cast<int>(id);
  SP_RETURN_IF_ERROR(map.string("name", joint.name));
  if (!map.has("parent")) return map.missing("parent");
  YAML::Node parent = map.node("parent");
  if (parent.IsScalar() && parent.Scalar() == "none") {
    joint.parent = 0;
  } else {
    double p = 0;
    SP_RETURN_IF_ERROR(readNumber(parent, src, map.pathOf("parent"), Range{1, 10, ""}, p));
    if (p != std::floor(p)) return src.error(parent, map.pathOf("parent") + " must be a joint id or 'none'");
    joint.parent = static_cast<int>(p);
  }
  if (joint.id == 1 && joint.parent != 0)
    return src.error(parent, "joint 1 (the pelvis) is the root; its parent must be 'none'");
  if (joint.id != 1 && joint.parent == 0)
    return src.error(parent, "only joint 1 (the pelvis) may have parent 'none'");
  if (joint.parent == joint.id) return src.error(parent, "joint " + std::to_string(joint.id) + " cannot be its own parent");
  SP_RETURN_IF_ERROR(map.vec2("pivot", joint.pivot, Range{-10, 10, "m"}, Eigen::Vector2d(0, 0)));
  Eigen::Vector2d limits;
  SP_RETURN_IF_ERROR(map.vec2("limits", limits, Range{-180, 180, "deg"}));
  if (limits[0] >= limits[1])
    return src.error(map.node("limits"), map.pathOf("limits") + " must be [min, max] with min < max; got [" +
                                             formatDegrees(limits[0]) + ", " + formatDegrees(limits[1]) + "]");
  joint.minAngle = limits[0] * kDegToRad;
  joint.maxAngle = limits[1] * kDegToRad;
  double rest = 0;
  SP_RETURN_IF_ERROR(map.number("rest", rest, Range{limits[0], limits[1], "deg"}, 0.0));
  if (!map.has("rest") && (0 < limits[0] || 0 > limits[1]))
    return src.error(map.node("limits"), "the limits of joint " + std::to_string(joint.id) +
                                             " exclude 0 deg; give a 'rest' angle inside them");
  joint.rest = rest * kDegToRad;

  bool isLeg = joint.id >= 7;
  if (map.has("pendulum")) {
    if (!isLeg) return src.error(map.node("pendulum"), "only the leg joints 7-10 swing as pendulums");
    Pendulum p;
    SP_RETURN_IF_ERROR(parsePendulum(map.node("pendulum"), src, map.pathOf("pendulum"), p));
    joint.pendulum = p;
  } else if (isLeg) {
    return map.missing("pendulum");
  }

  if (!map.has("part")) return map.missing("part");
  return parsePart(map.node("part"), src, map.pathOf("part"), joint.name, fs, deps, joint.part);
}

// One entry of `props` (dangling false) or `dangling`: the joint it is carried by, where, and
// its part; a dangling part also has limits, a rest angle and a pendulum.
Status parseExtraPart(const YAML::Node& node, const YamlSource& src, const std::string& path, bool dangling,
                      FileSystem& fs, ParseDeps& deps, ExtraPart& out) {
  std::vector<std::string> keys = {"name", "joint", "at", "part"};
  if (dangling) keys.insert(keys.end(), {"limits", "rest", "pendulum"});
  else keys.push_back("angle");
  YamlMap map(node, src, path, keys);
  SP_RETURN_IF_ERROR(map.status());
  std::string name;
  SP_RETURN_IF_ERROR(map.string("name", name));
  long joint = 0;
  SP_RETURN_IF_ERROR(map.integer("joint", joint, Range{-1e9, 1e9, ""}));
  if (joint < 1 || joint > kJointCount)
    return src.error(map.node("joint"), map.pathOf("joint") + ": the puppet has no joint " + std::to_string(joint) +
                                            " to carry '" + name + "'; " +
                                            (dangling ? "a dangling part hangs from" : "a prop is fixed to") +
                                            " the part of one of the joints 1-10");
  out.joint = static_cast<int>(joint);
  SP_RETURN_IF_ERROR(map.vec2("at", out.at, Range{-10, 10, "m"}, Eigen::Vector2d(0, 0)));
  if (dangling) {
    Eigen::Vector2d limits;
    SP_RETURN_IF_ERROR(map.vec2("limits", limits, Range{-180, 180, "deg"}));
    if (limits[0] >= limits[1])
      return src.error(map.node("limits"), map.pathOf("limits") + " must be [min, max] with min < max; got [" +
                                               formatDegrees(limits[0]) + ", " + formatDegrees(limits[1]) + "]");
    double rest = 0;
    SP_RETURN_IF_ERROR(map.number("rest", rest, Range{limits[0], limits[1], "deg"}, 0.0));
    if (!map.has("rest") && (0 < limits[0] || 0 > limits[1]))
      return src.error(map.node("limits"), "the limits of '" + name + "' exclude 0 deg; give a 'rest' angle inside them");
    out.minAngle = limits[0] * kDegToRad;
    out.maxAngle = limits[1] * kDegToRad;
    out.angle = rest * kDegToRad;
    if (!map.has("pendulum")) return map.missing("pendulum");
    SP_RETURN_IF_ERROR(parsePendulum(map.node("pendulum"), src, map.pathOf("pendulum"), out.pendulum));
  } else {
    double angle = 0;
    SP_RETURN_IF_ERROR(map.number("angle", angle, Range{-180, 180, "deg"}, 0.0));
    out.angle = angle * kDegToRad;
  }
  if (!map.has("part")) return map.missing("part");
  SP_RETURN_IF_ERROR(parsePart(map.node("part"), src, map.pathOf("part"), name, fs, deps, out.part));
  out.part.name = name;  // the entry's name is the part's (motion.json keys its outline by it)
  return Status::ok();
}

// `props` or `dangling`: a list of extra parts, each named apart from every other part.
Status parseExtraParts(const YamlMap& top, const std::string& key, bool dangling, const YamlSource& src,
                       FileSystem& fs, ParseDeps& deps, std::set<std::string>& names,
                       std::vector<ExtraPart>& out) {
  if (!top.has(key)) return Status::ok();
  YAML::Node list = top.node(key);
  if (!list.IsSequence()) return src.error(list, "'" + key + "' must be a list");
  for (size_t i = 0; i < list.size(); ++i) {
    ExtraPart extra;
    SP_RETURN_IF_ERROR(parseExtraPart(list[i], src, key + "[" + std::to_string(i) + "]", dangling, fs, deps, extra));
    if (!names.insert(extra.part.name).second)
      return src.error(list[i]["name"], "'" + extra.part.name + "' is already the name of another part of the "
                                        "puppet; every part needs its own name (motion.json keys them by it)");
    out.push_back(std::move(extra));
  }
  return Status::ok();
}

}  // namespace

std::string resolveRelative(const std::string& fromFile, const std::string& relative) {
  std::filesystem::path p(relative);
  if (p.is_relative()) p = std::filesystem::path(parentDir(fromFile)) / p;
  return p.lexically_normal().string();
}

StatusOr<Puppet> parsePuppetFile(FileSystem& fs, const std::string& path, ParseDeps& deps) {
  auto text = fs.readFile(path, kMaxYamlFileBytes);
  if (!text.isOk()) return text.status();  // an I/O error: the scene locates it at its 'puppet' line
  deps.files.push_back(path);
  YamlSource src{path, *text};
  auto root = deps.loadYaml(src);
  if (!root.isOk()) return root.status();
  YamlMap top(*root, src, "", {"name", "joints", "rods", "contact", "props", "dangling"});
  SP_RETURN_IF_ERROR(top.status());
  Puppet puppet;
  puppet.file = path;
  SP_RETURN_IF_ERROR(top.string("name", puppet.name));
  if (!top.has("joints")) return top.missing("joints");
  YAML::Node joints = top.node("joints");
  if (!joints.IsSequence()) return src.error(joints, "'joints' must be a list of the ten joints");

  std::map<int, Joint> byId;
  std::map<int, YAML::Node> parentNodes;
  for (size_t i = 0; i < joints.size(); ++i) {
    Joint joint;
    std::string jpath = "joints[" + std::to_string(i) + "]";
    SP_RETURN_IF_ERROR(parseJoint(joints[i], src, jpath, fs, deps, joint));
    if (byId.count(joint.id))
      return src.error(joints[i]["id"], "joint " + std::to_string(joint.id) + " is defined twice");
    parentNodes.emplace(joint.id, joints[i]["parent"]);
    byId[joint.id] = joint;
  }
  for (int id = 1; id <= kJointCount; ++id)
    if (!byId.count(id))
      return src.error(joints, "the puppet has no joint " + std::to_string(id) + " (" + kPaperJointNames[id] +
                                   "); a puppet has the ten joints 1-10 of the paper's Figure 4");
  // Every chain of parents must end at the pelvis.
  for (auto& [id, joint] : byId) {
    std::set<int> seen{id};
    int at = joint.parent;
    while (at != 0) {
      if (seen.count(at)) {
        std::string chain;
        for (int s : seen) chain += (chain.empty() ? "" : ", ") + std::to_string(s);
        return src.error(parentNodes.at(id), "joints " + chain + " form a cycle through their parents");
      }
      seen.insert(at);
      at = byId[at].parent;
    }
  }
  for (auto& [id, joint] : byId) puppet.joints.push_back(joint);

  if (top.has("rods")) {
    YAML::Node rods = top.node("rods");
    if (!rods.IsSequence()) return src.error(rods, "'rods' must be a list");
    for (size_t i = 0; i < rods.size(); ++i) {
      YamlMap r(rods[i], src, "rods[" + std::to_string(i) + "]", {"joint", "at"});
      SP_RETURN_IF_ERROR(r.status());
      Rod rod;
      long joint = 0;
      SP_RETURN_IF_ERROR(r.integer("joint", joint, Range{1, 10, ""}));
      rod.joint = static_cast<int>(joint);
      SP_RETURN_IF_ERROR(r.vec2("at", rod.attach, Range{-10, 10, "m"}));
      puppet.rods.push_back(rod);
    }
  }
  if (top.has("contact")) {
    YamlMap c(top.node("contact"), src, "contact", {"friction", "min_swing", "landing"});
    SP_RETURN_IF_ERROR(c.status());
    const FootContact defaults;
    SP_RETURN_IF_ERROR(c.number("friction", puppet.contact.friction, Range{0, 10, "", true}, defaults.friction));
    SP_RETURN_IF_ERROR(c.number("min_swing", puppet.contact.minSwing, Range{0, 10, "s"}, defaults.minSwing));
    SP_RETURN_IF_ERROR(c.number("landing", puppet.contact.landing, Range{0, 10, "s"}, defaults.landing));
  }
  std::set<std::string> names;
  for (const Joint& joint : puppet.joints) names.insert(joint.part.name);
  SP_RETURN_IF_ERROR(parseExtraParts(top, "props", false, src, fs, deps, names, puppet.props));
  SP_RETURN_IF_ERROR(parseExtraParts(top, "dangling", true, src, fs, deps, names, puppet.dangling));
  return puppet;
}

}  // namespace sp
