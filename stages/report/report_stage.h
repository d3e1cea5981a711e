// The report stage: out/<scene>/report.html, a page to look at after a build (video, contact
// sheet, arm joints over time, pelvis path, planner statistics, stage timings). Registered last;
// it reads every other stage's record and output when present.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pipeline/stage.h"

namespace sp {

// `upstream`: the stages whose records and outputs the report shows, in pipeline order.
std::unique_ptr<Stage> makeReportStage(std::vector<std::string> upstream);

}  // namespace sp
