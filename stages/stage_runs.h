// The heavy half of every stage, its run(). A stage's name, key and outputs are light and linked
// into every program; what run() calls (the planner, collisions, meshes, GL, sound, video) is
// reached through this table: linked in (tests, tools) or loaded from the module
// libsp_stage_runs.so when a stage first runs (the shadowplay command), so that a build with
// nothing to do never loads those libraries.
#pragma once

#include <string>
#include <vector>

#include "pipeline/stage.h"

namespace sp {

enum class RenderPoseSource;  // stages/render/render_stage.h

// One entry per stage: what its run() does.
struct StageRuns {
  Status (*parse)(StageContext& ctx);
  Status (*primary)(StageContext& ctx);
  Status (*secondary)(StageContext& ctx);
  Status (*legs)(StageContext& ctx);
  Status (*render)(RenderPoseSource source, StageContext& ctx);
  Status (*mix)(StageContext& ctx);
  Status (*encode)(StageContext& ctx);
  Status (*report)(const std::vector<std::string>& upstream, StageContext& ctx);
};

// Where a stage finds the table; called each time a stage runs.
using StageRunsSource = const StageRuns& (*)();

// The table linked into this program (stage_runs.cpp: it links every stage's run()).
const StageRuns& linkedStageRuns();

// The module's table, loaded on the first call (stage_runs_loader.cpp: links none of it).
const StageRuns& loadedStageRuns();

}  // namespace sp

// The module's one exported symbol: its table (stage_runs_module.cpp).
extern "C" const sp::StageRuns* sp_stage_runs_table();
