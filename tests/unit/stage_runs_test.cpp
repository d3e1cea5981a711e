// The stages' run() loaded from the module libsp_stage_runs.so, as the shadowplay command runs
// them, against the same run() linked in; and what a module that cannot be loaded does.
#include "stages/stage_runs.h"

#include <gtest/gtest.h>

#include "formats/scene_file.h"
#include "pipeline/interrupt.h"
#include "pipeline/module_loader.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/registry.h"
#include "tests/test_support.h"

namespace sp {
namespace {

// Builds the bridge up to `until` into `outDir`, with the stages' run() from `runs`.
Status buildBridge(StageRunsSource runs, const std::string& outDir, const std::string& until) {
  RealFileSystem fs;
  SilentProgress progress;
  StageEngine engine(fs, progress);
  SP_RETURN_IF_ERROR(registerStages(engine, runs));
  std::vector<StageOutcome> outcomes;
  return engine.build(testing::sourceDir() + "/scenes/bridge.yaml", outDir, BuildOptions{}, until, outcomes);
}

TEST(LoadedStageRuns, TheModulesParseWritesWhatTheLinkedParseWrites) {
  const std::string loaded = testing::makeTempDir(), linked = testing::makeTempDir();
  ASSERT_TRUE(buildBridge(loadedStageRuns, loaded, "parse").isOk());
  ASSERT_TRUE(buildBridge(linkedStageRuns, linked, "parse").isOk());
  const std::string sceneJson = testing::readAll(linked + "/" + kSceneJson);
  EXPECT_FALSE(sceneJson.empty());
  EXPECT_EQ(testing::readAll(loaded + "/" + kSceneJson), sceneJson);
  EXPECT_NE(&loadedStageRuns(), &linkedStageRuns());  // the module's own table, not this program's
}

// The interrupt flag lives in libsp_pipeline.so, one copy for the command and the module: a
// planner in the module stops when the command is interrupted.
TEST(LoadedStageRuns, AStageRunInTheModuleStopsWhenTheCommandIsInterrupted) {
  const std::string out = testing::makeTempDir();
  ASSERT_TRUE(buildBridge(linkedStageRuns, out, "parse").isOk());
  RealFileSystem fs;
  SilentProgress progress;
  BuildOptions options;
  StageContext ctx{fs, testing::sourceDir() + "/scenes/bridge.yaml", out, options, progress, {}, {}, {}};
  requestInterrupt();
  Status planned = loadedStageRuns().primary(ctx);
  clearInterrupt();
  EXPECT_EQ(planned.code(), StatusCode::kInterrupted) << planned.message();
}

TEST(ModuleLoaderDeathTest, AModuleThatCannotBeLoadedEndsTheProcessSayingWhatItDoes) {
  EXPECT_EXIT(loadModuleTable("libsp_no_such_module.so", "sp_table", "", "does nothing"),
              ::testing::ExitedWithCode(127), "cannot load libsp_no_such_module.so, which does nothing");
}

}  // namespace
}  // namespace sp
