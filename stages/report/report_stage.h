// The report stage: out/<scene>/report.html, a page to look at after a build (video, contact
// sheet, arm joints over time, pelvis path, planner statistics, stage timings). Registered last;
// it reads every other stage's record and output when present.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pipeline/file_system.h"
#include "pipeline/stage.h"
#include "stages/stage_runs.h"

namespace sp {

// `upstream`: the stages whose records and outputs the report shows, in pipeline order.
std::unique_ptr<Stage> makeReportStage(std::vector<std::string> upstream, StageRunsSource runs = linkedStageRuns);

// The stage's run() (report_run.cpp): the contact sheet, report.html and report.json.
Status runReportStage(const std::vector<std::string>& upstream, StageContext& ctx);

// The frame files the render stage recorded that exist, in order.
std::vector<std::string> renderedFrames(FileSystem& fs, const std::string& outDir);

}  // namespace sp
