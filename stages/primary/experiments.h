// The paper's experiments: Figure 8 (joint 5 along the path for plain RRT-Connect with 2 and 7
// key frames and the biased planner with 2) and Figure 9b (the swing yields inside the boiler).
#pragma once

#include <string>

#include "pipeline/file_system.h"
#include "pipeline/scene_model.h"
#include "pipeline/status.h"

namespace sp {

struct Fig8Options {
  std::string outDir = "out";  // files go to <outDir>/<scene stem>/fig8/
  int seeds = 20;
};

// `scene` comes parsed (the caller runs the parser). Runs the three experiments over `seeds` seeds, writes joint5.csv and joint5.png, and fills
// `report` with the periodicity measures per experiment.
Status runFig8Experiment(FileSystem& fs, const Scene& scene, const Fig8Options& options, std::string& report);

struct YieldOptions {
  int seeds = 20;
  std::string object = "boiler";  // the obstacle the character starts in
};

// Plans the scene with the biased planner over `seeds` seeds and reports the arm swing
// amplitude while the pelvis is inside `object` and once it is clear of it.
Status runYieldExperiment(FileSystem& fs, const Scene& scene, const YieldOptions& options, std::string& report);

}  // namespace sp
