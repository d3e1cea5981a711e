// Stage: one step of the build graph, and the context it runs in.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pipeline/file_system.h"
#include "pipeline/progress.h"
#include "pipeline/status.h"
#include "pipeline/written_frames.h"
#include "pipeline/written_hashes.h"

namespace sp {

// Named pieces that make up a stage's cache key (name -> hash or canonical text). The engine
// hashes them into the key and names the pieces that changed when it explains a rerun.
using KeyParts = std::map<std::string, std::string>;

// Settings of one build that stages may read.
struct BuildOptions {
  int jobs = 1;                    // -j: worker threads for stages that parallelise
  std::string planner = "biased";  // --planner: biased | plain
  std::string gl = "osmesa";       // --gl: osmesa | egl
  std::string format;              // --format: mp4 | png; empty = the scene's video.format
};

// What a stage may touch while it runs.
struct StageContext {
  FileSystem& fs;
  std::string sceneFile;            // the scene file being built
  std::string outDir;               // <out>/<scene stem>/: every stage file lives here
  const BuildOptions& options;
  Progress& progress;
  // Files outside outDir the stage read beyond its key parts (like a depfile); the engine
  // records their hashes and reruns the stage when one changes.
  std::vector<std::string> discoveredInputs;
  // Lines the stage wants in the build log (e.g. "phase 2 of 3 reused").
  std::vector<std::string> notes;
  // Hashes of outputs the stage wrote with the bytes in hand (writeFileAndRecordHash): the
  // engine then records them without reading the files back.
  WrittenHashes written;
  // The pixels of frame images written earlier in this build (the render stage's), for a
  // later stage to take instead of decoding the files; null outside a build.
  WrittenFrames* frames = nullptr;

  std::string outPath(const std::string& relative) const { return joinPath(outDir, relative); }
};

// One node of the build graph. Stages write their outputs through ctx.fs (atomically) and
// list them in outputs(); the engine hashes them, so a truncated or edited file reruns the stage.
class Stage {
 public:
  virtual ~Stage() = default;
  // Stage name as used by --until and status (parse, primary, ...).
  virtual std::string name() const = 0;
  // Bumped whenever the same inputs would produce different outputs.
  virtual std::string codeVersion() const = 0;
  // Names of the stages whose outputs this one reads.
  virtual std::vector<std::string> dependsOn() const = 0;
  // The pieces of the cache key: this stage's parameters and the hashes of what it reads.
  virtual StatusOr<KeyParts> keyParts(StageContext& ctx) = 0;
  // Output files, relative to outDir, after run() (or as last recorded).
  virtual std::vector<std::string> outputs(StageContext& ctx) = 0;
  // Does the work.
  virtual Status run(StageContext& ctx) = 0;
};

}  // namespace sp
