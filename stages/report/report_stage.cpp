#include "stages/report/report_stage.h"

#include "pipeline/hash.h"
#include "pipeline/stage_engine.h"
#include "stages/report/report_html.h"

namespace sp {

std::vector<std::string> renderedFrames(FileSystem& fs, const std::string& outDir) {
  std::vector<std::string> frames;
  auto stamp = StageEngine::readStamp(fs, outDir, "render");
  if (!stamp) return frames;
  for (auto& [path, hash] : stamp->outputs)
    if (path.rfind("frames/", 0) == 0 && fs.exists(joinPath(outDir, path))) frames.push_back(path);
  return frames;  // std::map order: zero-padded names sort in frame order
}

namespace {

class ReportStage : public Stage {
 public:
  ReportStage(std::vector<std::string> upstream, StageRunsSource runs) : upstream_(std::move(upstream)), runs_(runs) {}
  std::string name() const override { return "report"; }
  std::string codeVersion() const override { return "report-2"; }  // 2: the soundtrack, captions, walking figures
  // Only parse is required; the others are read when their records exist.
  std::vector<std::string> dependsOn() const override { return {"parse"}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    KeyParts parts;
    // Keyed on what each stage produced, not on its whole record, so that a stage that reruns
    // with the same outputs (a comment edit reruns parse) does not rerun the report (early cut-off).
    for (auto& stage : upstream_) {
      auto stamp = StageEngine::readStamp(ctx.fs, ctx.outDir, stage);
      KeyHasher outputs;
      if (stamp)
        for (auto& [path, hash] : stamp->outputs) outputs.add(path, hash);
      parts["stamp " + stage] = stamp ? outputs.hex() : "none";
    }
    return parts;
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    std::vector<std::string> out{kReportHtml, kReportRecord};
    if (!renderedFrames(ctx.fs, ctx.outDir).empty()) out.push_back(kContactSheetPng);
    return out;
  }

  Status run(StageContext& ctx) override { return runs_().report(upstream_, ctx); }

 private:
  std::vector<std::string> upstream_;  // the stages before the report, in pipeline order
  StageRunsSource runs_;
};

}  // namespace

std::unique_ptr<Stage> makeReportStage(std::vector<std::string> upstream, StageRunsSource runs) {
  return std::make_unique<ReportStage>(std::move(upstream), runs);
}

}  // namespace sp
