#include "formats/scene_file.h"
#include "stages/parse/parse_stage.h"
#include "stages/parse/scene_parser.h"

namespace sp {

Status runParseStage(StageContext& ctx) {
  ParseDeps deps;
  auto scene = parseSceneFile(ctx.fs, ctx.sceneFile, deps);
  if (!scene.isOk()) return scene.status();
  SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kSceneJson), sceneToJson(*scene)));
  SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kSourceMapJson), sourceMapJson(*scene)));
  ctx.discoveredInputs = deps.files;
  ctx.notes.push_back("read " + std::to_string(deps.files.size()) + " puppet and asset files");
  return Status::ok();
}

}  // namespace sp
