#include "stages/stage_runs.h"

#include "pipeline/module_loader.h"

namespace sp {

const StageRuns& loadedStageRuns() {
  static const StageRuns* runs = static_cast<const StageRuns*>(
      loadModuleTable("libsp_stage_runs.so", "sp_stage_runs_table", SP_STAGE_RUNS_MODULE, "runs the stages"));
  return *runs;
}

}  // namespace sp
