// The module libsp_stage_runs.so: every stage's run() (stage_runs.h), loaded by the shadowplay
// command when a stage first runs.
#include "stages/stage_runs.h"

extern "C" __attribute__((visibility("default"))) const sp::StageRuns* sp_stage_runs_table() {
  return &sp::linkedStageRuns();
}
