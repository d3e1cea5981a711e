#include "stages/report/report_inputs.h"

#include <nlohmann/json.hpp>

#include "pipeline/hash.h"

namespace sp {

namespace {

StatusOr<nlohmann::json> readJson(FileSystem& fs, const std::string& path) {
  auto text = fs.readFile(path);
  if (!text.isOk()) return text.status();
  auto value = nlohmann::json::parse(*text, nullptr, false);
  if (value.is_discarded()) return Status::failed("report: " + path + " is not valid JSON");
  return value;
}

}  // namespace

StatusOr<std::vector<PhaseStats>> readPhaseStats(FileSystem& fs, const std::string& outDir) {
  std::vector<PhaseStats> phases;
  std::string planPath = joinPath(outDir, "primary/plan.json");
  if (!fs.exists(planPath)) return phases;
  auto plan = readJson(fs, planPath);
  if (!plan.isOk()) return plan.status();
  nlohmann::json timings = nlohmann::json::object();  // phase file -> wall seconds, when recorded
  if (fs.exists(joinPath(outDir, "primary/timings.json"))) {
    auto t = readJson(fs, joinPath(outDir, "primary/timings.json"));
    if (t.isOk() && t->is_object()) timings = *t;
  }
  for (auto& actor : plan->value("actors", nlohmann::json::array())) {
    for (auto& entry : actor.value("phases", nlohmann::json::array())) {
      PhaseStats stats;
      stats.file = entry.value("file", "");
      stats.t0 = entry.value("t0", 0.0);
      stats.t1 = entry.value("t1", 0.0);
      auto phase = readJson(fs, joinPath(outDir, stats.file));
      if (!phase.isOk()) return phase.status();
      stats.actor = phase->value("actor", actor.value("name", ""));
      stats.phase = phase->value("phase", 0);
      stats.planner = phase->value("planner", "");
      const nlohmann::json statsJson = phase->value("stats", nlohmann::json::object());
      for (auto& [name, value] : statsJson.items())
        if (value.is_number()) stats.numbers[name] = value.get<double>();
      if (timings.contains(stats.file) && timings[stats.file].is_number())
        stats.numbers["wall seconds"] = timings[stats.file].get<double>();
      phases.push_back(stats);
    }
  }
  return phases;
}

StatusOr<std::optional<ActorMotion>> readActorMotion(FileSystem& fs, const std::string& outDir) {
  for (const char* name : {"motion.json", "trajectory.json"}) {
    std::string path = joinPath(outDir, name);
    if (!fs.exists(path)) continue;
    auto file = readJson(fs, path);
    if (!file.isOk()) return file.status();
    ActorMotion motion;
    motion.actor = file->value("actor", "");
    motion.source = name;
    for (auto& frame : file->value("frames", nlohmann::json::array())) {
      TimedPose pose;
      pose.t = frame.value("t", 0.0);
      pose.q = frame.value("q", std::vector<double>{});
      if (pose.q.size() != static_cast<size_t>(kDof))
        return Status::failed(std::string("report: a frame of ") + name + " does not have " +
                              std::to_string(kDof) + " values");
      motion.frames.push_back(std::move(pose));
    }
    const nlohmann::json walk = file->value("walk", nlohmann::json::object());
    for (auto& [key, value] : walk.items())
      if (value.is_number()) motion.walk[key] = value.get<double>();
    return std::optional<ActorMotion>(std::move(motion));
  }
  return std::optional<ActorMotion>();
}

std::vector<StageRecord> readStageRecords(FileSystem& fs, const std::string& outDir,
                                          const std::vector<std::string>& stages,
                                          const std::map<std::string, std::string>& previous) {
  std::vector<StageRecord> records;
  for (auto& name : stages) {
    StageRecord record;
    record.stage = name;
    auto text = fs.readFile(StageEngine::stampPath(outDir, name));
    auto stamp = text.isOk() ? Stamp::fromJson(*text) : std::nullopt;
    if (stamp) {
      record.recorded = true;
      record.seconds = stamp->seconds;
      record.stampHash = sha256Hex(*text);
      for (auto& [path, hash] : stamp->outputs) record.outputs.push_back(path);
      auto it = previous.find(name);
      record.ranNow = it == previous.end() || it->second != record.stampHash;
    }
    records.push_back(record);
  }
  return records;
}

}  // namespace sp
