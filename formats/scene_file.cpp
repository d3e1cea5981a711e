#include "formats/scene_file.h"

#include <nlohmann/json.hpp>

namespace sp {

std::string sourceMapJson(const Scene& scene) {
  nlohmann::json map;
  for (auto& actor : scene.actors) {
    nlohmann::json frames = nlohmann::json::array();
    for (auto& k : actor.keyframes) frames.push_back(k.where);
    map["actors"][actor.name]["keyframes"] = frames;
    map["actors"][actor.name]["where"] = actor.where;
    map["actors"][actor.name]["avoid"] = actor.avoidWhere;
  }
  return map.dump(1) + "\n";
}

StatusOr<Scene> loadParsedScene(StageContext& ctx) {
  auto text = ctx.fs.readFile(ctx.outPath(kSceneJson));
  if (!text.isOk()) return text.status();
  auto scene = sceneFromJson(*text);
  if (!scene.isOk()) return scene.status();
  auto map = ctx.fs.readFile(ctx.outPath(kSourceMapJson));
  if (map.isOk()) {
    auto j = nlohmann::json::parse(*map, nullptr, false);
    for (auto& actor : scene->actors) {
      if (j.is_discarded() || !j.contains("actors") || !j["actors"].contains(actor.name)) continue;
      const auto& entry = j["actors"][actor.name];
      const auto frames = entry.value("keyframes", nlohmann::json::array());
      for (size_t i = 0; i < actor.keyframes.size() && i < frames.size(); ++i)
        if (frames[i].is_string()) actor.keyframes[i].where = frames[i].get<std::string>();
      if (entry.contains("where") && entry["where"].is_string()) actor.where = entry["where"].get<std::string>();
      const auto avoid = entry.value("avoid", nlohmann::json::array());
      actor.avoidWhere.clear();
      for (size_t i = 0; i < actor.avoid.size(); ++i)
        actor.avoidWhere.push_back(i < avoid.size() && avoid[i].is_string() ? avoid[i].get<std::string>() : "");
    }
  }
  return scene;
}

StatusOr<nlohmann::json> readSceneJsonValue(StageContext& ctx, const std::string& stage) {
  auto text = ctx.fs.readFile(ctx.outPath(kSceneJson));
  if (!text.isOk()) return text.status();
  nlohmann::json scene = nlohmann::json::parse(*text, nullptr, false);
  if (scene.is_discarded() || !scene.is_object() || !scene.contains("actors") || !scene["actors"].is_array() ||
      scene["actors"].empty())
    return Status::ioError(stage + ": scene.json is unreadable");
  return scene;
}

StatusOr<KeyParts> perActorKeyParts(const nlohmann::json& scene,
                                    const std::function<StatusOr<KeyParts>(size_t)>& actorParts) {
  KeyParts parts;
  for (size_t a = 0; a < scene["actors"].size(); ++a) {
    auto actor = actorParts(a);
    if (!actor.isOk()) return actor.status();
    const std::string prefix = a == 0 ? "" : scene["actors"][a]["name"].get<std::string>() + " ";
    for (auto& [name, value] : *actor) parts[prefix + name] = value;
  }
  return parts;
}

}  // namespace sp
