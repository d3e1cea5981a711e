// Helpers for the secondary tests: scenes in temp folders, a parse + primary + secondary build,
// and the sub-frame checker the tests use (independent of the stage's own resolution).
#pragma once

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "../test_support.h"
#include "formats/trajectory_file.h"
#include "pipeline/file_system.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/parse/parse_stage.h"
#include "stages/primary/primary_stage.h"
#include "stages/secondary/secondary_stage.h"

namespace sp::testing {


// A small open scene (ground only on the actor's layer, a tree on another layer) with the
// given key frame lines and timing.easing (empty: no timing section, the default).
inline std::string writeWalkScene(const std::string& dir, const std::string& name, const std::string& keyframes,
                                  const std::string& easing = "ease") {
  std::string path = dir + "/" + name + ".yaml";
  std::ofstream f(path);
  f << "screen: {size: [3.2, 1.8], resolution: [320, 180], fps: 25}\n"
       "lantern: {position: [1.6, 1.2], distance: 1.0, size: 0.1, colour: [1, 0.8, 0.5], flicker: 0.0}\n"
       "layers:\n  - {name: trees, depth: 0.2}\n  - {name: stage, depth: 0.0}\n"
       "objects:\n"
       "  - {name: ground, layer: stage, polygon: [[0, 0], [3.2, 0], [3.2, 0.2], [0, 0.2]]}\n"
       "  - {name: tree, layer: trees, polygon: [[1.2, 0.2], [1.4, 0.2], [1.4, 1.5], [1.2, 1.5]]}\n"
       "actors:\n  - name: scholar\n    puppet: "
    << sourceDir() << "/puppets/scholar/puppet.yaml\n"
    << "    layer: stage\n    keyframes:\n"
    << keyframes << "pattern:\n  stride: 0.7\n  groups:\n"
    << "    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}\n"
    << "    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}\n"
    << "planner: {seed: 5, step: 0.05, iterations: 20000, restarts: 2}\n"
    << (easing.empty() ? std::string() : "timing: {easing: " + easing + "}\n");
  return path;
}

// Builds parse, primary and secondary of a scene into outDir.
inline Status buildSecondary(const std::string& scene, const std::string& outDir, std::vector<StageOutcome>& outcomes) {
  RealFileSystem fs;
  SilentProgress progress;
  StageEngine engine(fs, progress);
  Status s = engine.add(makeParseStage());
  if (s.isOk()) s = engine.add(makePrimaryStage());
  if (s.isOk()) s = engine.add(makeSecondaryStage());
  if (!s.isOk()) return s;
  BuildOptions options;
  outcomes.clear();
  return engine.build(scene, outDir, options, "", outcomes);
}

// Reads outDir/trajectory.json.
inline StatusOr<Trajectory> readTrajectory(const std::string& outDir) {
  return trajectoryFromJson(readAll(outDir + "/" + kTrajectoryFile));
}

}  // namespace sp::testing
