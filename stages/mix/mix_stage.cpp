#include "stages/mix/mix_stage.h"

#include <nlohmann/json.hpp>

#include "formats/frames_file.h"
#include "formats/mix_file.h"
#include "formats/scene_file.h"

namespace sp {

using nlohmann::json;

StatusOr<FilmLength> mixFilmLength(StageContext& ctx) {
  auto text = ctx.fs.readFile(ctx.outPath(kFramesIndexJson));
  if (!text.isOk()) return Status::failed("mix: the render stage has no frames.json; render first");
  auto index = framesIndexFromJson(*text);
  if (!index.isOk() || !(index->fps > 0)) return Status::failed("mix: frames.json is unreadable");
  return FilmLength{static_cast<long>(index->files.size()), index->fps};
}

namespace {

class MixStage : public Stage {
 public:
  explicit MixStage(StageRunsSource runs) : runs_(runs) {}
  std::string name() const override { return "mix"; }
  std::string codeVersion() const override { return "mix-1"; }
  std::vector<std::string> dependsOn() const override { return {"render"}; }

  StatusOr<KeyParts> keyParts(StageContext& ctx) override {
    auto text = ctx.fs.readFile(ctx.outPath(kSceneJson));
    if (!text.isOk()) return text.status();
    json scene = json::parse(*text, nullptr, false);
    if (scene.is_discarded()) return Status::ioError("mix: scene.json is unreadable");
    auto length = mixFilmLength(ctx);
    if (!length.isOk()) return length.status();
    // The clips (each with its file's hash) and the film's length: nothing else changes the mix.
    return KeyParts{{"audio", scene.value("audio", json::array()).dump()},
                    {"film length", json{{"frames", length->frames}, {"fps", length->fps}}.dump()}};
  }

  std::vector<std::string> outputs(StageContext& ctx) override {
    auto scene = loadParsedScene(ctx);
    if (scene.isOk() && scene->audio.empty()) return {kMixJson};
    return {kMixWav, kMixJson};
  }

  Status run(StageContext& ctx) override { return runs_().mix(ctx); }

 private:
  StageRunsSource runs_;
};

}  // namespace

std::unique_ptr<Stage> makeMixStage(StageRunsSource runs) { return std::make_unique<MixStage>(runs); }

}  // namespace sp
