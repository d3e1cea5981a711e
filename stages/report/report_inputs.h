// What the report shows, gathered from a build's output folder. Every file past scene.json is
// optional: the report describes whatever stages are registered and have run.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formats/mix_file.h"
#include "pipeline/scene_model.h"
#include "pipeline/stage_engine.h"

namespace sp {

// One stage's line in the report: its record and whether it ran in this build.
struct StageRecord {
  std::string stage;
  bool recorded = false;   // a stamp exists
  bool ranNow = false;     // its stamp changed since the report was last written
  double seconds = 0;      // wall time of its last run
  std::string stampHash;   // SHA-256 of the stamp file
  std::vector<std::string> outputs;
};

// Planner statistics of one primary phase (primary/phase-NN.json).
struct PhaseStats {
  std::string file;
  std::string actor;
  int phase = 0;
  double t0 = 0, t1 = 0;
  std::string planner;
  std::map<std::string, double> numbers;  // the numeric entries of "stats", by name
};

// One timed configuration of an actor.
struct TimedPose {
  double t = 0;
  std::vector<double> q;  // kDof values
};

// The per-frame motion of one actor and which file it came from.
struct ActorMotion {
  std::string actor;
  std::string source;  // motion.json or the actor's trajectory file
  std::vector<TimedPose> frames;
  std::map<std::string, double> walk;  // motion.json's walking figures (issue 13), by name
};

// The soundtrack as mix.json describes it.
using SoundSummary = MixSummary;

struct ReportInputs {
  Scene scene;
  std::vector<StageRecord> stages;     // in pipeline order, the report itself left out
  std::vector<PhaseStats> phases;
  std::vector<ActorMotion> motions;    // per actor, in scene order (empty before secondary)
  std::vector<std::string> frames;     // frame files, relative to the out folder, in order
  std::optional<std::string> video;    // <scene>.mp4 when encode wrote it
  std::optional<SoundSummary> sound;   // when the mix stage mixed clips
  std::optional<std::string> captionsFile;  // <scene>.vtt when encode wrote it
};

// Reads the phase files that primary/plan.json lists.
StatusOr<std::vector<PhaseStats>> readPhaseStats(FileSystem& fs, const std::string& outDir);
// Every actor's motion from motion.json, else from the trajectory files of `scene`'s actors;
// empty when neither exists.
StatusOr<std::vector<ActorMotion>> readActorMotions(FileSystem& fs, const std::string& outDir, const Scene& scene);
// Reads mix.json; nullopt when it does not exist or the film is silent.
StatusOr<std::optional<SoundSummary>> readSoundSummary(FileSystem& fs, const std::string& outDir);
// The stamps of the given stages; `previous` maps stage -> stamp hash as the last report saw it.
std::vector<StageRecord> readStageRecords(FileSystem& fs, const std::string& outDir,
                                          const std::vector<std::string>& stages,
                                          const std::map<std::string, std::string>& previous);

}  // namespace sp
