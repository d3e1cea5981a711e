// shadowplay: the command line. Only this file prints and picks exit codes.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli/exception_guard.h"
#include "cli/image_compare.h"
#include "cli/loaded_commands.h"
#include "serve/serve_server.h"
#include "pipeline/build_lock.h"
#include "pipeline/diagnostic.h"
#include "pipeline/interrupt.h"
#include "pipeline/stage_engine.h"
#include "stages/registry.h"

#ifndef SHADOWPLAY_VERSION
#define SHADOWPLAY_VERSION "0.0.0"
#endif

namespace {

using namespace sp;

int exitCodeFor(const Status& s) {
  switch (s.code()) {
    case StatusCode::kOk: return 0;
    case StatusCode::kUsage: return 2;
    case StatusCode::kInterrupted: return 130;
    default: return 1;
  }
}

std::string sceneOutDir(const std::string& out, const std::string& scene) {
  return joinPath(out, fileStem(scene));
}

void sayWaiting(const std::string& who) { std::fprintf(stderr, "shadowplay: %s; waiting...\n", who.c_str()); }

std::string formatLog(const std::string& scene, const std::vector<StageOutcome>& outcomes, const Status& status) {
  std::ostringstream log;
  log << "scene " << scene << "\n";
  for (auto& o : outcomes) {
    log << o.stage << "\t" << (o.ran ? "ran" : "cached") << "\t" << o.seconds << " s";
    if (o.ran) log << "\t" << o.reason;
    log << "\n";
    for (auto& n : o.notes) log << "\t" << n << "\n";
  }
  log << (status.isOk() ? "ok" : "failed: " + status.message()) << "\n";
  return log.str();
}

Status checkUntil(const std::string& until, bool& existsNow, const std::vector<std::string>& built) {
  existsNow = true;
  if (until.empty()) return Status::ok();
  const auto& all = pipelineStageNames();
  if (std::find(all.begin(), all.end(), until) == all.end()) {
    std::string list;
    for (auto& n : all) list += (list.empty() ? "" : ", ") + n;
    return Status::usage("unknown stage '" + until + "'" + didYouMean(until, all) + " (stages: " + list + ")");
  }
  existsNow = std::find(built.begin(), built.end(), until) != built.end();
  return Status::ok();
}

Status buildOne(const std::string& scene, const std::string& out, const BuildOptions& options,
                const std::string& until, bool explain, bool wait) {
  RealFileSystem fs;
  auto progress = makeStderrProgress();
  StageEngine engine(fs, *progress);
  SP_RETURN_IF_ERROR(registerStages(engine, loadedStageRuns));
  std::vector<std::string> built = engine.stageNames();
  bool untilExists = true;
  SP_RETURN_IF_ERROR(checkUntil(until, untilExists, built));
  if (!fs.exists(scene)) return Status::badInput(scene + ": error: scene file not found");

  std::string outDir = sceneOutDir(out, scene);
  SP_RETURN_IF_ERROR(fs.makeDirs(outDir));
  BuildLock lock;
  SP_RETURN_IF_ERROR(lock.acquire(outDir, wait, sayWaiting));

  std::vector<StageOutcome> outcomes;
  Status status = engine.build(scene, outDir, options, untilExists ? until : "", outcomes);
  (void)fs.writeFileAtomicUnsynced(joinPath(outDir, "build.log"), formatLog(scene, outcomes, status));

  std::string stem = fileStem(scene);
  int ran = 0;
  for (auto& o : outcomes) {
    if (!o.ran) continue;
    ++ran;
    if (explain) std::printf("%s: %s ran: %s\n", stem.c_str(), o.stage.c_str(), o.reason.c_str());
  }
  if (status.code() == StatusCode::kInterrupted) {
    std::string kept;
    for (auto& o : outcomes)
      if (!o.failed) kept += (kept.empty() ? "" : ", ") + o.stage;
    return Status::interrupted(status.message() + "; kept finished stages: " + (kept.empty() ? "none" : kept));
  }
  if (!status.isOk()) return status;
  if (ran == 0)
    std::printf("%s: nothing to do; %zu stage%s up to date\n", stem.c_str(), outcomes.size(),
                outcomes.size() == 1 ? "" : "s");
  else
    std::printf("%s: %d stage%s ran, %zu cached -> %s/\n", stem.c_str(), ran, ran == 1 ? "" : "s",
                outcomes.size() - static_cast<size_t>(ran), outDir.c_str());
  if (!untilExists || until.empty()) {
    std::vector<std::string> missing;
    for (auto& n : pipelineStageNames())
      if (std::find(built.begin(), built.end(), n) == built.end()) missing.push_back(n);
    if (!missing.empty()) {
      std::string list;
      for (auto& n : missing) list += (list.empty() ? "" : ", ") + n;
      bool encoded = std::find(built.begin(), built.end(), "encode") != built.end();
      std::printf("%s: stopped after '%s': %s not implemented yet%s\n", stem.c_str(), built.back().c_str(),
                  list.c_str(), encoded ? "" : ", so no video was made");
    }
  }
  return Status::ok();
}

Status statusOne(const std::string& scene, const std::string& out, const BuildOptions& options) {
  RealFileSystem fs;
  SilentProgress progress;
  StageEngine engine(fs, progress);
  SP_RETURN_IF_ERROR(registerStages(engine, loadedStageRuns));
  if (!fs.exists(scene)) return Status::badInput(scene + ": error: scene file not found");
  auto states = engine.status(scene, sceneOutDir(out, scene), options);
  auto built = engine.stageNames();
  for (auto& s : states)
    std::printf("%-10s %s%s%s\n", s.stage.c_str(), s.fresh ? "fresh" : "stale", s.fresh ? "" : ": ",
                s.reason.c_str());
  for (auto& n : pipelineStageNames())
    if (std::find(built.begin(), built.end(), n) == built.end())
      std::printf("%-10s not implemented yet\n", n.c_str());
  return Status::ok();
}

Status cleanOne(const std::string& scene, const std::string& out) {
  RealFileSystem fs;
  std::string outDir = sceneOutDir(out, scene);
  if (!fs.exists(outDir)) {
    std::printf("%s: nothing to clean\n", outDir.c_str());
    return Status::ok();
  }
  BuildLock lock;
  SP_RETURN_IF_ERROR(lock.acquire(outDir, false));
  for (auto& name : fs.listDir(outDir))
    if (name != ".lock") SP_RETURN_IF_ERROR(fs.removeTree(joinPath(outDir, name)));
  lock.release();
  SP_RETURN_IF_ERROR(fs.removeFile(joinPath(outDir, ".lock")));
  SP_RETURN_IF_ERROR(fs.removeTree(outDir));
  std::printf("%s: removed\n", outDir.c_str());
  return Status::ok();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shadowplay: turns a shadow-play scene (puppets, layered scenery, a few key frames) into a film.\n"
               "Stages: parse -> primary -> secondary -> legs -> render -> mix -> encode -> report; each caches its\n"
               "output under <out>/<scene>/ and reruns only when its inputs changed.",
               "shadowplay"};
  app.set_version_flag("--version", std::string("shadowplay ") + SHADOWPLAY_VERSION);
  app.require_subcommand(1);
  app.footer("Examples:\n"
             "  shadowplay build scenes/bridge.yaml            build the film: out/bridge/bridge.mp4\n"
             "  shadowplay build scenes/*.yaml -j 2 --explain  build several scenes, saying why each stage ran\n"
             "  shadowplay build scenes/boiler.yaml --until primary\n"
             "  shadowplay status scenes/bridge.yaml           which stages are fresh, which stale and why\n"
             "  shadowplay serve scenes/bridge.yaml            rebuild on every save, watch it in a browser\n"
             "Scene and puppet formats: docs/scene-format.md, docs/puppet-format.md.\n"
             "Exit codes: 0 ok, 1 bad input, a failed stage or an internal error, 2 usage, 130 interrupted.");

  std::vector<std::string> scenes;
  std::string out = "out", until, sceneArg;
  BuildOptions options;
  options.jobs = std::max(1u, std::thread::hardware_concurrency());
  bool explain = false, noWait = false;

  auto* build = app.add_subcommand("build", "Build scenes up to a stage (default: all stages)");
  build->add_option("SCENE", scenes, "Scene files (scenes/<name>.yaml)")->required()->check(CLI::ExistingFile);
  build->add_option("--out", out, "Output folder; a scene's files go to <out>/<scene>/")->capture_default_str();
  build->add_option("-j,--jobs", options.jobs, "Parallel jobs for stages that parallelise")
      ->check(CLI::Range(1, 256))->capture_default_str();
  build->add_flag("--explain", explain, "Print one line per stage that ran, saying why");
  build->add_option("--until", until, "Stop after this stage (parse, primary, secondary, legs, render, mix, encode, report)");
  build->add_option("--planner", options.planner, "Primary planner: biased (the paper's) or plain (OMPL RRTConnect)")
      ->check(CLI::IsMember({"biased", "plain"}))->capture_default_str();
  build->add_option("--gl", options.gl, "GL backend for rendering")
      ->check(CLI::IsMember({"osmesa", "egl"}))->capture_default_str();
  build->add_option("--format", options.format, "Output: mp4 (H.264 video) or png (the frame sequence only); "
                                               "default: the scene's video.format")
      ->check(CLI::IsMember({"mp4", "png"}));
  build->add_flag("--no-wait", noWait, "Fail instead of waiting when another build holds the output folder");

  auto* status = app.add_subcommand("status", "Say for each stage whether it is fresh or stale, and why");
  status->add_option("SCENE", sceneArg, "Scene file")->required()->check(CLI::ExistingFile);
  status->add_option("--out", out, "Output folder")->capture_default_str();

  ServeOptions serveOptions;
  auto* serve = app.add_subcommand("serve", "Build a scene, rebuild it on every save of the scene or anything it "
                                            "reads, and show it in a browser (127.0.0.1 only)");
  serve->add_option("SCENE", serveOptions.scene, "Scene file")->required()->check(CLI::ExistingFile);
  serve->add_option("--port", serveOptions.port, "Port on 127.0.0.1; 0 picks a free one")
      ->check(CLI::Range(0, 65535))->capture_default_str();
  serve->add_option("--out", out, "Output folder")->capture_default_str();
  serve->add_option("-j,--jobs", serveOptions.jobs, "Parallel jobs for each build (default: the build's)")
      ->check(CLI::Range(1, 256));

  auto* clean = app.add_subcommand("clean", "Remove a scene's outputs");
  clean->add_option("SCENE", sceneArg, "Scene file")->required();
  clean->add_option("--out", out, "Output folder")->capture_default_str();

  std::string compareA, compareB, diffOut;
  CompareTolerance tolerance;
  auto* compare = app.add_subcommand("compare", "Compare two images or two frame folders (golden tests): exit 0 "
                                                "within tolerance, 1 outside, 2 on bad input");
  compare->add_option("A", compareA, "Expected image or folder of PNG frames")->required();
  compare->add_option("B", compareB, "Actual image or folder")->required();
  compare->add_option("--diff", diffOut, "Write the amplified difference (of the worst frame) to this PNG");
  compare->add_option("--min-psnr", tolerance.minPsnr, "Smallest PSNR accepted, dB")->capture_default_str();
  compare->add_option("--min-ssim", tolerance.minSsim, "Smallest SSIM accepted")->capture_default_str();
  compare->add_option("--threshold", tolerance.threshold, "A pixel differs when a channel differs by more")
      ->capture_default_str();
  compare->add_option("--max-share", tolerance.maxShareOver, "Largest share of differing pixels accepted")
      ->capture_default_str();

  // --- experiment (issue 3): the paper's Figure 8 and the boiler's swing yield ---
  std::string experimentName, experimentScene, experimentOut = "out", experimentObject = "boiler";
  int experimentSeeds = 20;
  auto* experiment = app.add_subcommand("experiment", "Run one of the paper's experiments: fig8 (Figure 8) or yield (Figure 9b)");
  experiment->add_option("NAME", experimentName, "fig8 | yield")->required()->check(CLI::IsMember({"fig8", "yield"}));
  experiment->add_option("SCENE", experimentScene, "Scene file")->required()->check(CLI::ExistingFile);
  experiment->add_option("--out", experimentOut, "Output folder; files go to <out>/<scene>/fig8/")->capture_default_str();
  experiment->add_option("--seeds", experimentSeeds, "Seeds per experiment")->check(CLI::Range(1, 1000))->capture_default_str();
  experiment->add_option("--object", experimentObject, "yield: the obstacle the actor starts in")->capture_default_str();
  auto runExperiment = [&]() -> Status {
    ExperimentRequest request{experimentName, experimentScene, experimentOut, experimentSeeds, experimentObject};
    std::string report;
    SP_RETURN_IF_ERROR(loadedCommands().experiment(request, report));
    std::fputs(report.c_str(), stdout);
    return Status::ok();
  };
  // --- end experiment ---

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  installInterruptHandlers();
  // A file-size limit (ulimit -f) then fails the write with EFBIG, reported like a full disk,
  // instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  Status result;
  // Nothing may escape as an abort: what a stage did not turn into a Status is a bug, reported
  // as one (exit 1), after the stages' atomic writes have left every earlier output whole.
  return exitCodeCatchingExceptions([&]() -> int {
    if (*build) {
      for (auto& scene : scenes) {
        result = buildOne(scene, out, options, until, explain, !noWait);
        if (!result.isOk()) break;
      }
    } else if (*status) {
      result = statusOne(sceneArg, out, options);
    } else if (*clean) {
      result = cleanOne(sceneArg, out);
    } else if (*serve) {
      std::error_code ec;
      serveOptions.program = std::filesystem::read_symlink("/proc/self/exe", ec).string();
      if (ec) serveOptions.program = argv[0];
      serveOptions.out = out;
      serveOptions.sceneOut = sceneOutDir(out, serveOptions.scene);
      RealFileSystem fs;
      result = fs.makeDirs(serveOptions.sceneOut);
      if (result.isOk())
        result = runServe(serveOptions, [](const std::string& line) {
          std::printf("%s\n", line.c_str());
          std::fflush(stdout);
        });
    } else if (*experiment) {
      result = runExperiment();
    } else if (*compare) {
      std::string worst;
      auto d = loadedCommands().compare(compareA, compareB, tolerance, diffOut, &worst);
      if (!d.isOk()) {
        std::fprintf(stderr, "%s\n", d.status().message().c_str());
        return 2;
      }
      std::printf("PSNR %.2f dB, SSIM %.5f, largest channel difference %d, %.4f%% of pixels over %d%s%s\n", d->psnr,
                  d->ssim, d->maxChannelDiff, 100 * d->shareOver, tolerance.threshold,
                  worst == compareA ? "" : ("; worst frame " + worst).c_str(), d->within ? "" : ": OUTSIDE tolerance");
      return d->within ? 0 : 1;
    }
    if (!result.isOk()) {
      if (result.code() == StatusCode::kInternal)
        std::fprintf(stderr, "shadowplay: internal error: %s; please report this with the input\n", result.message().c_str());
      else
        std::fprintf(stderr, "%s\n", result.message().c_str());
      if (result.code() == StatusCode::kUsage) std::fprintf(stderr, "Run 'shadowplay --help' for usage.\n");
    }
    return exitCodeFor(result);
  }, stderr);
}
