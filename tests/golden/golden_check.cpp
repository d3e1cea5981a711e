// The golden tests (run by ctest, see CMakeLists.txt). One program, four modes:
//   golden_check build  SCENE WORK GOLDEN   builds SCENE through render into WORK/out (fresh)
//   golden_check plan   SCENE WORK GOLDEN   primary phase files vs GOLDEN/<scene>/plan.json
//   golden_check motion SCENE WORK GOLDEN   motion.json vs GOLDEN/<scene>/motion.json (tolerances)
//   golden_check frames SCENE WORK GOLDEN   key-frame renders vs GOLDEN/<scene>/frames/*.png
// With SHADOWPLAY_UPDATE_GOLDENS=1 the checks rewrite the goldens instead of comparing.
// Exit: 0 pass (or updated), 1 outside tolerance, 2 bad use or unreadable input, 77 skipped.
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "cli/image_compare.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/registry.h"
#include "tests/golden/golden_data.h"
#include "tests/golden/golden_frames.h"

namespace {

using namespace sp;

constexpr int kSkip = 77;

struct Args {
  std::string mode, scene, work, golden, stem, outDir, goldenDir;
  bool update = false;
};

int fail(const std::string& message) {
  std::printf("FAIL: %s\n", message.c_str());
  return 1;
}

int badInput(const Status& s) {
  std::printf("golden_check: %s\n", s.message().c_str());
  return 2;
}

int build(const Args& a, RealFileSystem& fs) {
  SilentProgress progress;
  StageEngine engine(fs, progress);
  Status s = registerStages(engine);
  if (!s.isOk()) return badInput(s);
  auto names = engine.stageNames();
  std::string until = std::find(names.begin(), names.end(), "render") != names.end() ? "render" : "";
  (void)fs.removeTree(a.outDir);
  BuildOptions options;
  options.jobs = 2;
  std::vector<StageOutcome> outcomes;
  s = engine.build(a.scene, a.outDir, options, until, outcomes);
  if (!s.isOk()) return fail(a.scene + ": build failed: " + s.message());
  for (auto& o : outcomes) std::printf("%s: %s %.2f s\n", o.stage.c_str(), o.ran ? "ran" : "cached", o.seconds);
  return 0;
}

// Compares (or in update mode writes) one JSON golden; `compare` lists differences.
template <typename Compare>
int checkJson(const Args& a, RealFileSystem& fs, const std::string& name, const nlohmann::json& actual, Compare compare) {
  std::string path = joinPath(a.goldenDir, name);
  if (a.update) {
    Status s = fs.makeDirs(a.goldenDir);
    if (s.isOk()) s = fs.writeFileAtomic(path, actual.dump(1) + "\n");
    if (!s.isOk()) return badInput(s);
    std::printf("updated %s\n", path.c_str());
    return 0;
  }
  auto text = fs.readFile(path);
  if (!text.isOk()) return fail("no golden " + path + "; create it with SHADOWPLAY_UPDATE_GOLDENS=1 ctest -R golden");
  auto expected = nlohmann::json::parse(*text, nullptr, false);
  if (expected.is_discarded()) return fail(path + " is not JSON");
  auto diffs = compare(expected, actual);
  if (diffs.empty()) {
    std::printf("ok: %s matches %s\n", a.stem.c_str(), path.c_str());
    return 0;
  }
  for (auto& d : diffs) std::printf("  %s\n", d.c_str());
  return fail(a.stem + ": " + name + " differs from the golden " + path +
              " (if intended: SHADOWPLAY_UPDATE_GOLDENS=1 ctest -R golden)");
}

int plan(const Args& a, RealFileSystem& fs) {
  auto digest = golden::planDigest(fs, a.outDir);
  if (!digest.isOk()) return badInput(digest.status());
  return checkJson(a, fs, "plan.json", *digest, golden::comparePlans);
}

int motion(const Args& a, RealFileSystem& fs) {
  std::string goldenPath = joinPath(a.goldenDir, "motion.json");
  if (!fs.exists(joinPath(a.outDir, "motion.json"))) {
    if (fs.exists(goldenPath)) return fail(a.stem + ": no motion.json was built, but " + goldenPath + " expects one");
    std::printf("skipped: no motion.json (the legs stage is not registered)\n");
    return kSkip;
  }
  auto digest = golden::motionDigest(fs, a.outDir);
  if (!digest.isOk()) return badInput(digest.status());
  return checkJson(a, fs, "motion.json", *digest,
                   [](const nlohmann::json& e, const nlohmann::json& g) { return golden::compareMotions(e, g); });
}

int frames(const Args& a, RealFileSystem& fs) {
  auto sceneText = fs.readFile(joinPath(a.outDir, "scene.json"));
  if (!sceneText.isOk()) return badInput(sceneText.status());
  auto scene = sceneFromJson(*sceneText);
  if (!scene.isOk()) return badInput(scene.status());
  long frameCount = static_cast<long>(fs.listDir(joinPath(a.outDir, "frames")).size());
  auto picks = golden::goldenFrameIndices(*scene, frameCount);
  if (picks.empty()) return fail(a.stem + ": no frames were rendered");
  std::string goldenFrames = joinPath(a.goldenDir, "frames");
  std::vector<std::string> names;
  for (long i : picks) {
    char name[32];
    std::snprintf(name, sizeof name, "%05ld.png", i + 1);
    names.push_back(name);
  }
  if (a.update) {
    (void)fs.removeTree(goldenFrames);
    Status made = fs.makeDirs(goldenFrames);
    if (!made.isOk()) return badInput(made);
    for (auto& n : names) {
      auto bytes = fs.readFile(joinPath(a.outDir, "frames/" + n));
      if (!bytes.isOk()) return badInput(bytes.status());
      Status s = fs.writeFileAtomic(joinPath(goldenFrames, n), *bytes);
      if (!s.isOk()) return badInput(s);
    }
    std::printf("updated %zu frames in %s\n", names.size(), goldenFrames.c_str());
    return 0;
  }
  CompareTolerance tolerance;
  tolerance.minPsnr = 45;
  tolerance.minSsim = 0.995;
  tolerance.threshold = 8;
  tolerance.maxShareOver = 0.0005;
  std::vector<golden::FrameFailure> failures;
  std::string failDir = joinPath(a.work, "failures/" + a.stem);
  (void)fs.removeTree(failDir);
  if (fs.listDir(goldenFrames) != names)
    std::printf("note: the golden frames in %s are not the key frames picked now; update the goldens\n", goldenFrames.c_str());
  for (auto& n : names) {
    cv::Mat actual = cv::imread(joinPath(a.outDir, "frames/" + n), cv::IMREAD_COLOR);
    cv::Mat expected = cv::imread(joinPath(goldenFrames, n), cv::IMREAD_COLOR);
    golden::FrameFailure f{n, {}, ""};
    cv::Mat diff;
    if (actual.empty()) return badInput(Status::ioError("cannot read the rendered frame " + n));
    if (expected.empty()) {
      f.problem = "no golden frame";
      expected = cv::Mat::zeros(actual.size(), actual.type());
    } else if (expected.size() != actual.size()) {
      f.problem = "size differs";
      cv::resize(expected, expected, actual.size());
    }
    auto d = compareImages(expected, actual, tolerance, &diff);
    if (!d.isOk()) return badInput(d.status());
    f.diff = *d;
    std::printf("%s %s: PSNR %.2f dB, SSIM %.5f, max diff %d, %.4f%% over\n", a.stem.c_str(), n.c_str(), d->psnr, d->ssim,
                d->maxChannelDiff, 100 * d->shareOver);
    if (d->within && f.problem.empty()) continue;
    std::string stem = n.substr(0, n.find('.'));
    (void)fs.makeDirs(failDir);
    cv::imwrite(joinPath(failDir, stem + "-expected.png"), expected);
    cv::imwrite(joinPath(failDir, stem + "-actual.png"), actual);
    cv::imwrite(joinPath(failDir, stem + "-diff.png"), diff);
    failures.push_back(f);
  }
  if (failures.empty()) return 0;
  auto page = golden::writeFailurePage(fs, failDir, a.stem, failures, tolerance);
  if (!page.isOk()) return badInput(page.status());
  return fail(a.stem + ": " + std::to_string(failures.size()) + " golden frame(s) outside tolerance; see " + *page +
              " (if intended: SHADOWPLAY_UPDATE_GOLDENS=1 ctest -R golden)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: golden_check build|plan|motion|frames SCENE.yaml WORK GOLDEN\n");
    return 2;
  }
  Args a;
  a.mode = argv[1];
  a.scene = argv[2];
  a.work = argv[3];
  a.golden = argv[4];
  a.stem = fileStem(a.scene);
  a.outDir = joinPath(a.work, "out/" + a.stem);
  a.goldenDir = joinPath(a.golden, a.stem);
  const char* update = std::getenv("SHADOWPLAY_UPDATE_GOLDENS");
  a.update = update && std::string(update) == "1";
  RealFileSystem fs;
  if (a.mode == "build") return build(a, fs);
  if (a.mode == "plan") return plan(a, fs);
  if (a.mode == "motion") return motion(a, fs);
  if (a.mode == "frames") return frames(a, fs);
  std::fprintf(stderr, "golden_check: unknown mode '%s'\n", a.mode.c_str());
  return 2;
}
