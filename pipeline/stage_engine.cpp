#include "pipeline/stage_engine.h"

#include <chrono>
#include <nlohmann/json.hpp>

#include "pipeline/hash.h"
#include "pipeline/interrupt.h"

namespace sp {

using nlohmann::json;

std::string Stamp::toJson() const {
  json j;
  j["stage"] = stage;
  j["version"] = version;
  j["key"] = key;
  j["parts"] = parts;
  j["deps"] = deps;
  j["outputs"] = outputs;
  j["seconds"] = seconds;
  return j.dump(2) + "\n";
}

std::optional<Stamp> Stamp::fromJson(const std::string& text) {
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    Stamp s;
    s.stage = j.at("stage").get<std::string>();
    s.version = j.at("version").get<std::string>();
    s.key = j.at("key").get<std::string>();
    s.parts = j.at("parts").get<KeyParts>();
    s.deps = j.at("deps").get<std::map<std::string, std::string>>();
    s.outputs = j.at("outputs").get<std::map<std::string, std::string>>();
    s.seconds = j.value("seconds", 0.0);
    return s;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

namespace {

std::string keyOf(const std::string& stage, const std::string& version, const KeyParts& parts) {
  KeyHasher h;
  h.add("stage", stage).add("version", version);
  for (auto& [name, value] : parts) h.add(name, value);
  return h.hex();
}

// Names the key parts that differ between two records.
std::string describePartChanges(const KeyParts& before, const KeyParts& after) {
  std::string out;
  auto append = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  for (auto& [name, value] : after) {
    auto it = before.find(name);
    if (it == before.end()) append(name + " is new");
    else if (it->second != value) append(name + " changed");
  }
  for (auto& [name, value] : before)
    if (!after.count(name)) append(name + " was removed");
  return out;
}

}  // namespace

Status StageEngine::add(std::unique_ptr<Stage> stage) {
  for (auto& dep : stage->dependsOn()) {
    bool found = false;
    for (auto& s : stages_) found = found || s->name() == dep;
    if (!found)
      return Status::internal("stage '" + stage->name() + "' depends on '" + dep +
                              "', which was not added before it");
  }
  stages_.push_back(std::move(stage));
  return Status::ok();
}

std::vector<std::string> StageEngine::stageNames() const {
  std::vector<std::string> names;
  for (auto& s : stages_) names.push_back(s->name());
  return names;
}

std::string StageEngine::hashCachePath(const std::string& outDir) { return joinPath(outDir, ".hash-cache.json"); }

std::string StageEngine::stampPath(const std::string& outDir, const std::string& stage) {
  return joinPath(outDir, ".stamps/" + stage + ".json");
}

std::optional<Stamp> StageEngine::readStamp(FileSystem& fs, const std::string& outDir, const std::string& stage) {
  auto text = fs.readFile(stampPath(outDir, stage));
  return text.isOk() ? Stamp::fromJson(*text) : std::nullopt;
}

int StageEngine::removeTempFiles(FileSystem& fs, const std::string& dir) {
  int removed = 0;
  for (auto& name : fs.listDir(dir)) {
    std::string path = joinPath(dir, name);
    if (name.find(kTempMarker) != std::string::npos) {
      if (fs.removeFile(path).isOk()) ++removed;
      continue;
    }
    removed += removeTempFiles(fs, path);
  }
  return removed;
}

Status StageEngine::checkFresh(Stage& stage, StageContext& ctx, HashCache& hashes, Stamp& next,
                               std::string& reason) {
  auto parts = stage.keyParts(ctx);
  if (!parts.isOk()) return parts.status();
  next.stage = stage.name();
  next.version = stage.codeVersion();
  next.parts.clear();
  for (auto& [name, value] : *parts) next.parts[name] = sha256Hex(value);
  next.key = keyOf(next.stage, next.version, next.parts);

  auto text = fs_.readFile(stampPath(ctx.outDir, stage.name()));
  if (!text.isOk()) {
    reason = "no record of an earlier run";
    return Status::ok();
  }
  auto previous = Stamp::fromJson(*text);
  if (!previous || previous->stage != stage.name()) {
    reason = "its record is unreadable";
    return Status::ok();
  }
  if (previous->version != next.version) {
    reason = "code version changed (" + previous->version + " -> " + next.version + ")";
    return Status::ok();
  }
  if (previous->key != next.key) {
    reason = describePartChanges(previous->parts, next.parts);
    if (reason.empty()) reason = "its key changed";
    return Status::ok();
  }
  for (auto& [path, hash] : previous->deps) {
    auto now = hashes.hashFile(path);
    if (!now.isOk()) {
      reason = path + " is gone";
      return Status::ok();
    }
    if (*now != hash) {
      reason = path + " changed";
      return Status::ok();
    }
  }
  if (previous->outputs.empty()) {
    reason = "it recorded no outputs";
    return Status::ok();
  }
  for (auto& [path, hash] : previous->outputs) {
    auto now = hashes.hashFile(ctx.outPath(path));
    if (!now.isOk()) {
      reason = "output " + path + " is missing";
      return Status::ok();
    }
    if (*now != hash) {
      reason = "output " + path + " is damaged or was edited";
      return Status::ok();
    }
  }
  next.deps = previous->deps;
  next.outputs = previous->outputs;
  reason.clear();
  return Status::ok();
}

Status StageEngine::build(const std::string& sceneFile, const std::string& outDir,
                          const BuildOptions& options, const std::string& until,
                          std::vector<StageOutcome>& outcomes) {
  if (!until.empty()) {
    bool known = false;
    for (auto& s : stages_) known = known || s->name() == until;
    if (!known) return Status::usage("unknown stage '" + until + "'");
  }
  SP_RETURN_IF_ERROR(fs_.makeDirs(joinPath(outDir, ".stamps")));
  removeTempFiles(fs_, outDir);
  HashCache hashes(fs_, hashCachePath(outDir));
  Status built = buildStages(sceneFile, outDir, options, until, hashes, outcomes);
  Status saved = hashes.save();  // what was hashed before a failure still saves work next time
  return built.isOk() ? saved : built;
}

Status StageEngine::buildStages(const std::string& sceneFile, const std::string& outDir, const BuildOptions& options,
                                const std::string& until, HashCache& hashes, std::vector<StageOutcome>& outcomes) {
  WrittenFrames frames;  // one build's: freed when the build ends
  for (auto& stage : stages_) {
    if (interruptRequested()) return Status::interrupted("interrupted before stage " + stage->name());
    StageContext ctx{fs_, sceneFile, outDir, options, progress_, {}, {}, {}};
    ctx.frames = &frames;
    Stamp next;
    std::string reason;
    SP_RETURN_IF_ERROR(checkFresh(*stage, ctx, hashes, next, reason));
    StageOutcome outcome;
    outcome.stage = stage->name();
    if (!reason.empty()) {
      outcome.ran = true;
      outcome.reason = reason;
      auto t0 = std::chrono::steady_clock::now();
      Status status = stage->run(ctx);
      outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      outcome.notes = ctx.notes;
      if (!status.isOk()) {
        outcome.failed = true;
        outcomes.push_back(outcome);
        return status;
      }
      next.deps.clear();
      for (auto& path : ctx.discoveredInputs) {
        auto hash = hashes.hashFile(path);
        if (!hash.isOk()) return hash.status();
        next.deps[path] = *hash;
      }
      next.outputs.clear();
      for (auto& path : stage->outputs(ctx)) {
        auto hash = hashes.hashFile(ctx.outPath(path), &ctx.written);
        if (!hash.isOk())
          return Status::internal("stage " + stage->name() + " did not write its output " + path);
        next.outputs[path] = *hash;
      }
      next.seconds = outcome.seconds;
      SP_RETURN_IF_ERROR(fs_.writeFileAtomic(stampPath(outDir, stage->name()), next.toJson()));
    }
    outcomes.push_back(outcome);
    if (stage->name() == until) break;
  }
  return Status::ok();
}

std::vector<StageState> StageEngine::status(const std::string& sceneFile, const std::string& outDir,
                                            const BuildOptions& options) {
  std::vector<StageState> states;
  std::string staleUpstream;
  HashCache hashes(fs_, hashCachePath(outDir));  // read-only here: status writes nothing
  for (auto& stage : stages_) {
    StageState state;
    state.stage = stage->name();
    StageContext ctx{fs_, sceneFile, outDir, options, progress_, {}, {}, {}};
    Stamp next;
    std::string reason;
    Status s = checkFresh(*stage, ctx, hashes, next, reason);
    if (!s.isOk()) reason = s.message();
    if (reason.empty() && !staleUpstream.empty()) reason = "upstream stage " + staleUpstream + " is stale";
    state.fresh = reason.empty();
    state.reason = reason;
    if (!state.fresh && staleUpstream.empty()) staleUpstream = stage->name();
    states.push_back(state);
  }
  return states;
}

}  // namespace sp
