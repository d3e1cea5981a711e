#include "stages/stage_runs.h"

#include "pipeline/module_loader.h"

namespace sp {

const StageRuns& loadedStageRuns() {
#ifdef SP_STAGE_RUNS_MODULE
  const char* fallback = SP_STAGE_RUNS_MODULE;
#else
  const char* fallback = "";
#endif
  static const StageRuns* runs = static_cast<const StageRuns*>(
      loadModuleTable("libsp_stage_runs.so", "sp_stage_runs_table", fallback, "runs the stages"));
  return *runs;
}

}  // namespace sp
