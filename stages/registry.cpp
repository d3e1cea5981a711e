#include "stages/registry.h"

#include "stages/encode/encode_stage.h"
#include "stages/legs/legs_stage.h"
#include "stages/mix/mix_stage.h"
#include "stages/parse/parse_stage.h"
#include "stages/primary/primary_stage.h"
#include "stages/render/render_stage.h"
#include "stages/report/report_stage.h"
#include "stages/secondary/secondary_stage.h"

namespace sp {

const std::vector<std::string>& pipelineStageNames() {
  static const std::vector<std::string> names{"parse", "primary", "secondary", "legs",
                                              "render", "mix", "encode", "report"};
  return names;
}

Status registerStages(StageEngine& engine, StageRunsSource runs) {
  SP_RETURN_IF_ERROR(engine.add(makeParseStage(runs)));
  SP_RETURN_IF_ERROR(engine.add(makePrimaryStage(runs)));
  SP_RETURN_IF_ERROR(engine.add(makeSecondaryStage(runs)));
  SP_RETURN_IF_ERROR(engine.add(makeLegsStage(runs)));
  SP_RETURN_IF_ERROR(engine.add(makeRenderStage(RenderPoseSource::kMotionFile, runs)));
  SP_RETURN_IF_ERROR(engine.add(makeMixStage(runs)));
  SP_RETURN_IF_ERROR(engine.add(makeEncodeStage(runs)));
  std::vector<std::string> upstream = pipelineStageNames();
  upstream.pop_back();  // the report itself
  SP_RETURN_IF_ERROR(engine.add(makeReportStage(std::move(upstream), runs)));
  return Status::ok();
}

}  // namespace sp
