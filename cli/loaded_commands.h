// The commands whose work links heavy libraries: `compare` (OpenCV's quality module) and
// `experiment` (the scene parser and the planner). Their code is in the module
// libsp_commands.so, loaded when one of them runs, so that `shadowplay build` never loads it.
#pragma once

#include <string>

#include "cli/image_compare.h"
#include "pipeline/status.h"

namespace sp {

// What `shadowplay experiment` was asked for.
struct ExperimentRequest {
  std::string name;    // fig8 | yield
  std::string scene;   // the scene file
  std::string outDir;  // fig8: files go to <outDir>/<scene>/fig8/
  int seeds = 20;
  std::string object;  // yield: the obstacle the actor starts in
};

// The module's table: one entry per command.
struct LoadedCommands {
  // comparePaths (cli/image_compare.h).
  StatusOr<ImageDiff> (*compare)(const std::string& a, const std::string& b, const CompareTolerance& tolerance,
                                 const std::string& diffPath, std::string* worstFrame);
  // Parses the scene and runs the experiment; `report` receives the figures to print.
  Status (*experiment)(const ExperimentRequest& request, std::string& report);
};

// The module's table, loaded on the first call.
const LoadedCommands& loadedCommands();

}  // namespace sp

// The module's one exported symbol: its table (commands_module.cpp).
extern "C" const sp::LoadedCommands* sp_commands_table();
