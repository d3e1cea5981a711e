// The module libsp_commands.so: the work of `compare` and `experiment` (loaded_commands.h).
#include "cli/image_compare.h"
#include "cli/loaded_commands.h"
#include "pipeline/file_system.h"
#include "stages/parse/scene_parser.h"
#include "stages/primary/experiments.h"

namespace sp {
namespace {

Status runExperiment(const ExperimentRequest& request, std::string& report) {
  RealFileSystem fs;
  ParseDeps deps;
  auto scene = parseSceneFile(fs, request.scene, deps);
  if (!scene.isOk()) return scene.status();
  if (request.name == "fig8") {
    Fig8Options o;
    o.outDir = request.outDir;
    o.seeds = request.seeds;
    return runFig8Experiment(fs, *scene, o, report);
  }
  YieldOptions o;
  o.seeds = request.seeds;
  o.object = request.object;
  return runYieldExperiment(fs, *scene, o, report);
}

}  // namespace
}  // namespace sp

extern "C" __attribute__((visibility("default"))) const sp::LoadedCommands* sp_commands_table() {
  static const sp::LoadedCommands table{sp::comparePaths, sp::runExperiment};
  return &table;
}
