// noop_bench: how long a rebuild that has nothing to do takes, with the stat cache (outputs
// answered from their size, mtime and inode) and without it (the cache removed before each
// run, so every output and discovered input is read and hashed, as before the cache), side by
// side; then the same no-op as a user runs it (the shadowplay command beside this binary, process
// start included), that process's start alone (`shadowplay --version`) and how many shared
// objects it loads at start; then that a truncated frame is still caught. Prints figures;
// asserts nothing.
//
//   noop_bench [--scene scenes/bridge.yaml] [--out DIR] [--runs N]
// With --out pointing at an earlier build of the scene, the first (full) build is skipped.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "pipeline/file_system.h"
#include "pipeline/progress.h"
#include "pipeline/stage_engine.h"
#include "stages/registry.h"

namespace {

using Clock = std::chrono::steady_clock;

int fail(const sp::Status& s) {
  std::fprintf(stderr, "noop_bench: %s\n", s.message().c_str());
  return 1;
}

// One build; its wall time in ms, and how many stages ran.
sp::StatusOr<double> timedBuild(sp::StageEngine& engine, const std::string& scene, const std::string& out,
                                int& ran) {
  std::vector<sp::StageOutcome> outcomes;
  sp::BuildOptions options;
  options.jobs = 2;
  auto t0 = Clock::now();
  sp::Status s = engine.build(scene, out, options, "", outcomes);
  double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  if (!s.isOk()) return s;
  ran = 0;
  for (auto& o : outcomes) ran += o.ran ? 1 : 0;
  return ms;
}

// Wall time in ms of running `args` (output to /dev/null) to its exit; negative if it failed.
double timedCommand(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  auto t0 = Clock::now();
  pid_t pid = 0;
  int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? ms : -1;
}

// How many shared objects the program at `path` loads at start: the lines `ldd` prints; -1 if
// ldd could not be run.
int sharedObjectsAtStart(const std::string& path) {
  std::FILE* ldd = popen(("ldd '" + path + "'").c_str(), "r");
  if (ldd == nullptr) return -1;
  int lines = 0;
  for (int c; (c = std::fgetc(ldd)) != EOF;) lines += c == '\n';
  return pclose(ldd) == 0 ? lines : -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene = "scenes/bridge.yaml", out;
  int runs = 7;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scene")) scene = argv[i + 1];
    if (!std::strcmp(argv[i], "--out")) out = argv[i + 1];
    if (!std::strcmp(argv[i], "--runs")) runs = std::max(1, std::atoi(argv[i + 1]));
  }
  if (out.empty()) {
    char pattern[] = "/tmp/sp-noop-XXXXXX";
    out = mkdtemp(pattern);
  }
  sp::RealFileSystem fs;
  sp::SilentProgress progress;
  sp::StageEngine engine(fs, progress);
  if (sp::Status s = sp::registerStages(engine); !s.isOk()) return fail(s);
  const std::string dir = sp::joinPath(out, sp::fileStem(scene));
  int ran = 0;
  auto first = timedBuild(engine, scene, dir, ran);
  if (!first.isOk()) return fail(first.status());
  std::printf("noop_bench on %s -> %s\nfirst build: %.0f ms, %d stages ran\n", scene.c_str(), dir.c_str(), *first, ran);

  long long bytes = 0;
  for (auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) bytes += static_cast<long long>(e.file_size());

  std::vector<double> warm, cold;
  for (int r = 0; r < runs; ++r) {
    std::filesystem::remove(sp::StageEngine::hashCachePath(dir));
    auto c = timedBuild(engine, scene, dir, ran);
    if (!c.isOk()) return fail(c.status());
    if (ran) std::printf("warning: %d stages ran in a no-op build\n", ran);
    cold.push_back(*c);
    auto w = timedBuild(engine, scene, dir, ran);  // the cache the cold run just saved
    if (!w.isOk()) return fail(w.status());
    if (ran) std::printf("warning: %d stages ran in a no-op build\n", ran);
    warm.push_back(*w);
  }
  std::printf("output folder: %.1f MB\n", bytes / 1e6);
  std::printf("no-op rebuild, median of %d: without the stat cache %.1f ms, with it %.1f ms (%.1fx faster)\n", runs,
              median(cold), median(warm), median(cold) / median(warm));

  // The same no-op through the command a user types, and that command's process start alone.
  const std::string cli = sp::joinPath(std::filesystem::read_symlink("/proc/self/exe").parent_path().string(), "shadowplay");
  if (std::filesystem::exists(cli)) {
    std::vector<double> command, start;
    for (int r = 0; r < runs; ++r) {
      command.push_back(timedCommand({cli, "build", scene, "--out", out}));
      start.push_back(timedCommand({cli, "--version"}));
    }
    if (*std::min_element(command.begin(), command.end()) < 0 || *std::min_element(start.begin(), start.end()) < 0) {
      std::printf("warning: %s failed\n", cli.c_str());
    } else {
      std::printf("the command, median of %d: `shadowplay build` %.1f ms, of which process start and exit "
                  "(`shadowplay --version`) %.1f ms; it loads %d shared objects at start (ldd)\n", runs,
                  median(command), median(start), sharedObjectsAtStart(cli));
    }
  }

  // A truncated frame must still rerun the render stage.
  const std::string frame = sp::joinPath(dir, "frames/00001.png");
  if (std::filesystem::exists(frame)) {
    std::filesystem::resize_file(frame, std::filesystem::file_size(frame) / 2);
    std::vector<sp::StageOutcome> outcomes;
    sp::BuildOptions options;
    options.jobs = 2;
    if (sp::Status s = engine.build(scene, dir, options, "", outcomes); !s.isOk()) return fail(s);
    for (auto& o : outcomes)
      if (o.ran) std::printf("after truncating frames/00001.png: %s reran (%s)\n", o.stage.c_str(), o.reason.c_str());
  }
  return 0;
}
