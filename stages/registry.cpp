#include "stages/registry.h"

#include "stages/parse/parse_stage.h"

namespace sp {

const std::vector<std::string>& pipelineStageNames() {
  static const std::vector<std::string> names{"parse", "primary", "secondary", "legs",
                                              "render", "encode", "report"};
  return names;
}

Status registerStages(StageEngine& engine) {
  SP_RETURN_IF_ERROR(engine.add(makeParseStage()));
  return Status::ok();
}

}  // namespace sp
