// Runs one `shadowplay build` as a child process, so that a build the author's newer save makes
// stale can be stopped the way Ctrl-C stops one (SIGINT: temp files removed, finished stages
// kept), and so that every build starts from a fresh process as `build` does.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace sp {

// How one child build ended.
struct BuildRun {
  int exitCode = -1;      // the child's exit code; 128 + the signal when a signal ended it
  bool cancelled = false; // stopped because `cancel()` said so
  std::string out;        // what it printed to stdout
  std::string err;        // what it printed to stderr (progress lines included)
};

// Runs `argv` (argv[0] a path to the program) and collects its output. While it runs,
// `cancel()` is polled about every 50 ms; once it returns true the child gets SIGINT and is
// waited for.
BuildRun runChildBuild(const std::vector<std::string>& argv, const std::function<bool()>& cancel);

// The last line of `stderr` text that a build printed about its failure, with the source line
// and caret that follow a located message; progress lines ("stage: 3/9 (33%)") are left out.
std::string buildErrorText(const std::string& err);

}  // namespace sp
