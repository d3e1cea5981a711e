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

Status registerStages(StageEngine& engine) {
  SP_RETURN_IF_ERROR(engine.add(makeParseStage()));
  SP_RETURN_IF_ERROR(engine.add(makePrimaryStage()));
  SP_RETURN_IF_ERROR(engine.add(makeSecondaryStage()));
  SP_RETURN_IF_ERROR(engine.add(makeLegsStage()));
  SP_RETURN_IF_ERROR(engine.add(makeRenderStage()));
  SP_RETURN_IF_ERROR(engine.add(makeMixStage()));
  SP_RETURN_IF_ERROR(engine.add(makeEncodeStage()));
  std::vector<std::string> upstream = pipelineStageNames();
  upstream.pop_back();  // the report itself
  SP_RETURN_IF_ERROR(engine.add(makeReportStage(std::move(upstream))));
  return Status::ok();
}

}  // namespace sp
