#include "stages/report/report_stage.h"

#include <nlohmann/json.hpp>

#include "formats/scene_file.h"
#include "pipeline/stage_engine.h"
#include "stages/report/contact_sheet.h"
#include "stages/report/report_html.h"

namespace sp {

namespace {

// The MP4 the encode stage recorded, if any.
std::optional<std::string> encodedVideo(FileSystem& fs, const std::string& outDir, const std::string& sceneName) {
  auto stamp = StageEngine::readStamp(fs, outDir, "encode");
  std::string name = sceneName + ".mp4";
  if (stamp && stamp->outputs.count(name) && fs.exists(joinPath(outDir, name))) return name;
  return std::nullopt;
}

// stage -> stamp hash as the previous report saw them.
std::map<std::string, std::string> previousStamps(FileSystem& fs, const std::string& outDir) {
  std::map<std::string, std::string> seen;
  auto text = fs.readFile(joinPath(outDir, kReportRecord));
  if (!text.isOk()) return seen;
  auto record = nlohmann::json::parse(*text, nullptr, false);
  if (record.is_discarded() || !record.contains("stamps") || !record["stamps"].is_object()) return seen;
  for (auto& [stage, hash] : record["stamps"].items())
    if (hash.is_string()) seen[stage] = hash.get<std::string>();
  return seen;
}

}  // namespace

Status runReportStage(const std::vector<std::string>& upstream, StageContext& ctx) {
  auto scene = loadParsedScene(ctx);
  if (!scene.isOk()) return scene.status();
  ReportInputs in;
  in.scene = *scene;
  in.stages = readStageRecords(ctx.fs, ctx.outDir, upstream, previousStamps(ctx.fs, ctx.outDir));
  auto phases = readPhaseStats(ctx.fs, ctx.outDir);
  if (!phases.isOk()) return phases.status();
  in.phases = *phases;
  auto motions = readActorMotions(ctx.fs, ctx.outDir, in.scene);
  if (!motions.isOk()) return motions.status();
  in.motions = std::move(*motions);
  in.frames = renderedFrames(ctx.fs, ctx.outDir);
  in.video = encodedVideo(ctx.fs, ctx.outDir, scene->name);
  auto sound = readSoundSummary(ctx.fs, ctx.outDir);
  if (!sound.isOk()) return sound.status();
  in.sound = *sound;
  if (ctx.fs.exists(ctx.outPath(scene->name + ".vtt"))) in.captionsFile = scene->name + ".vtt";

  std::string sheet;
  if (!in.frames.empty()) {
    auto png = contactSheetPng(ctx.fs, ctx.outDir, in.frames, scene->screen.fps);
    if (!png.isOk()) return png.status();
    SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kContactSheetPng), *png));
    sheet = kContactSheetPng;
  } else {
    SP_RETURN_IF_ERROR(ctx.fs.removeFile(ctx.outPath(kContactSheetPng)));
  }
  nlohmann::json record = {{"format", "shadowplay-report/1"}, {"stamps", nlohmann::json::object()}};
  for (auto& s : in.stages)
    if (s.recorded) record["stamps"][s.stage] = s.stampHash;
  SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kReportHtml), reportHtml(in, sheet)));
  SP_RETURN_IF_ERROR(ctx.fs.writeFileAtomic(ctx.outPath(kReportRecord), record.dump(1) + "\n"));
  ctx.notes.push_back("wrote " + ctx.outPath(kReportHtml));
  return Status::ok();
}


}  // namespace sp
