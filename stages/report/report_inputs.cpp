#include "stages/report/report_inputs.h"

#include <nlohmann/json.hpp>

#include "formats/mix_file.h"
#include "formats/motion_file.h"
#include "formats/phase_file.h"
#include "formats/trajectory_file.h"
#include "pipeline/hash.h"

namespace sp {

StatusOr<std::optional<SoundSummary>> readSoundSummary(FileSystem& fs, const std::string& outDir) {
  const std::string path = joinPath(outDir, kMixJson);
  if (!fs.exists(path)) return std::optional<SoundSummary>();
  auto text = fs.readFile(path);
  if (!text.isOk()) return text.status();
  auto sound = mixSummaryFromJson(*text);
  if (!sound.isOk()) return Status::failed("report: " + sound.status().message());
  return *sound;
}

StatusOr<std::vector<PhaseStats>> readPhaseStats(FileSystem& fs, const std::string& outDir) {
  std::vector<PhaseStats> phases;
  const std::string planPath = joinPath(outDir, kPlanIndexJson);
  if (!fs.exists(planPath)) return phases;
  auto planText = fs.readFile(planPath);
  if (!planText.isOk()) return planText.status();
  auto plan = planIndexFromJson(*planText);
  if (!plan.isOk()) return Status::failed("report: " + plan.status().message());
  nlohmann::json timings = nlohmann::json::object();  // phase file -> wall seconds, when recorded
  if (auto t = fs.readFile(joinPath(outDir, "primary/timings.json")); t.isOk()) {
    auto value = nlohmann::json::parse(*t, nullptr, false);
    if (!value.is_discarded() && value.is_object()) timings = value;
  }
  for (const PlanIndex::ActorPhases& actor : plan->actors) {
    for (const PlanIndex::Phase& entry : actor.phases) {
      auto text = fs.readFile(joinPath(outDir, entry.file));
      if (!text.isOk()) return text.status();
      auto summary = readPhaseSummary(*text);
      if (!summary.isOk()) return Status::failed("report: " + entry.file + ": " + summary.status().message());
      PhaseStats stats;
      stats.file = entry.file;
      stats.t0 = entry.t0;
      stats.t1 = entry.t1;
      stats.actor = summary->actor.empty() ? actor.name : summary->actor;
      stats.phase = summary->phase;
      stats.planner = summary->planner;
      stats.numbers = summary->stats;
      if (timings.contains(stats.file) && timings[stats.file].is_number())
        stats.numbers["wall seconds"] = timings[stats.file].get<double>();
      phases.push_back(stats);
    }
  }
  return phases;
}

namespace {

// The frames of a motion or trajectory file as the report plots them.
template <typename Frame>
std::vector<TimedPose> timedPoses(const std::vector<Frame>& frames) {
  std::vector<TimedPose> poses;
  for (const Frame& f : frames) poses.push_back({f.t, std::vector<double>(f.q.begin(), f.q.end())});
  return poses;
}

}  // namespace

StatusOr<std::vector<ActorMotion>> readActorMotions(FileSystem& fs, const std::string& outDir, const Scene& scene) {
  std::vector<ActorMotion> motions;
  if (fs.exists(joinPath(outDir, kMotionJson))) {
    auto text = fs.readFile(joinPath(outDir, kMotionJson));
    if (!text.isOk()) return text.status();
    auto motion = motionFileFromJson(*text);
    if (!motion.isOk()) return Status::failed("report: " + motion.status().message());
    for (const MotionActor& a : motion->actors) {
      ActorMotion actor{a.actor, kMotionJson, timedPoses(a.frames), {}};
      actor.walk = a.walk;
      motions.push_back(std::move(actor));
    }
    return motions;
  }
  for (size_t a = 0; a < scene.actors.size(); ++a) {
    const std::string file = trajectoryFilePath(static_cast<int>(a), scene.actors[a].name);
    if (!fs.exists(joinPath(outDir, file))) continue;
    auto text = fs.readFile(joinPath(outDir, file));
    if (!text.isOk()) return text.status();
    auto trajectory = trajectoryFromJson(*text);
    if (!trajectory.isOk()) return Status::failed("report: " + file + ": " + trajectory.status().message());
    motions.push_back(ActorMotion{trajectory->actor, file, timedPoses(trajectory->frames), {}});
  }
  return motions;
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
