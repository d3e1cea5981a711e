#include "stages/stage_runs.h"

#include "stages/encode/encode_stage.h"
#include "stages/legs/legs_stage.h"
#include "stages/mix/mix_stage.h"
#include "stages/parse/parse_stage.h"
#include "stages/primary/primary_stage.h"
#include "stages/render/render_stage.h"
#include "stages/report/report_stage.h"
#include "stages/secondary/secondary_stage.h"

namespace sp {

const StageRuns& linkedStageRuns() {
  static const StageRuns runs{runParseStage,  runPrimaryStage, runSecondaryStage, runLegsStage,
                              runRenderStage, runMixStage,     runEncodeStage,    runReportStage};
  return runs;
}

}  // namespace sp
