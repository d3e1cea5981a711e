// StageEngine: runs the stage graph make-style — a stage reruns only when its key changed or
// its outputs are missing or damaged, and an unchanged output stops a rebuild from spreading.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/hash_cache.h"
#include "pipeline/stage.h"

namespace sp {

// What happened to one stage in a build.
struct StageOutcome {
  std::string stage;
  bool ran = false;
  bool failed = false;  // it ran and did not finish
  std::string reason;  // why it ran (empty when cached)
  double seconds = 0;
  std::vector<std::string> notes;
};

// Whether one stage is up to date, and why not.
struct StageState {
  std::string stage;
  bool fresh = false;
  std::string reason;
};

// The record a stage leaves after a successful run (<outDir>/.stamps/<stage>.json).
struct Stamp {
  std::string stage;
  std::string version;
  std::string key;
  KeyParts parts;                               // part name -> hash of the part
  std::map<std::string, std::string> deps;      // discovered input path -> content hash
  std::map<std::string, std::string> outputs;   // output path (relative) -> content hash
  double seconds = 0;

  std::string toJson() const;
  static std::optional<Stamp> fromJson(const std::string& text);
};

class StageEngine {
 public:
  StageEngine(FileSystem& fs, Progress& progress) : fs_(fs), progress_(progress) {}

  // Adds a stage; its dependencies must be added first.
  Status add(std::unique_ptr<Stage> stage);
  // The stage names in run order.
  std::vector<std::string> stageNames() const;

  // Runs every stage up to and including `until` (all when empty). On failure the outcomes of
  // the stages that finished are still in `outcomes`.
  Status build(const std::string& sceneFile, const std::string& outDir, const BuildOptions& options,
               const std::string& until, std::vector<StageOutcome>& outcomes);
  // Says for each stage whether it is fresh, without running anything.
  std::vector<StageState> status(const std::string& sceneFile, const std::string& outDir,
                                 const BuildOptions& options);

  // Where the stat cache of an output folder lives (machine-local, never an output).
  static std::string hashCachePath(const std::string& outDir);
  // Where a stage's stamp lives.
  static std::string stampPath(const std::string& outDir, const std::string& stage);
  // The stamp a stage left under `outDir`, if it is there and readable.
  static std::optional<Stamp> readStamp(FileSystem& fs, const std::string& outDir, const std::string& stage);
  // Removes temporary files a killed build left under `dir`; returns how many.
  static int removeTempFiles(FileSystem& fs, const std::string& dir);

 private:
  // Computes the stage's key; empty reason when its stamp proves it fresh. File hashes come
  // through `hashes`, which reads only files whose stat changed.
  Status checkFresh(Stage& stage, StageContext& ctx, HashCache& hashes, Stamp& next, std::string& reason);

  // build()'s loop over the stages.
  Status buildStages(const std::string& sceneFile, const std::string& outDir, const BuildOptions& options,
                     const std::string& until, HashCache& hashes, std::vector<StageOutcome>& outcomes);

  FileSystem& fs_;
  Progress& progress_;
  std::vector<std::unique_ptr<Stage>> stages_;
};

}  // namespace sp
