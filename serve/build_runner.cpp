#include "serve/build_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <regex>
#include <sstream>

extern char** environ;

namespace sp {

BuildRun runChildBuild(const std::vector<std::string>& argv, const std::function<bool()>& cancel) {
  BuildRun run;
  int outPipe[2], errPipe[2];
  if (::pipe2(outPipe, O_CLOEXEC) != 0) return run;
  if (::pipe2(errPipe, O_CLOEXEC) != 0) {
    ::close(outPipe[0]);
    ::close(outPipe[1]);
    return run;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(outPipe[1]);
  ::close(errPipe[1]);
  if (spawned != 0) {
    ::close(outPipe[0]);
    ::close(errPipe[0]);
    run.err = "cannot start " + argv[0];
    return run;
  }
  pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&run.out, &run.err};
  char buffer[8192];
  int status = 0;
  bool exited = false;
  // Reads until the child has exited and its pipes hold nothing more (a grandchild that keeps
  // them open does not keep the build running).
  for (;;) {
    if (!exited && !run.cancelled && cancel && cancel()) {
      run.cancelled = true;
      ::kill(pid, SIGINT);
    }
    if (!exited) exited = ::waitpid(pid, &status, WNOHANG) == pid;
    int ready = ::poll(fds, 2, exited ? 0 : 50);
    if (ready < 0 && errno != EINTR) break;
    bool read = false;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<size_t>(n));
        read = true;
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
      }
    }
    if ((exited && !read) || (fds[0].fd < 0 && fds[1].fd < 0)) break;
  }
  for (auto& f : fds)
    if (f.fd >= 0) ::close(f.fd);
  while (!exited && ::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

std::string buildErrorText(const std::string& err) {
  static const std::regex progress(R"(^[a-z]+: [0-9]+/[0-9]+ \([0-9]+%\)$)");
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    auto cr = line.rfind('\r');  // a progress bar redraws its line
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (line.empty() || std::regex_match(line, progress)) continue;
    lines.push_back(line);
  }
  // A located message is "file:line:col: error: ..." then the source line and the caret.
  static const std::regex located(R"(^[^ :]+:[0-9]+:[0-9]+: )");
  for (size_t i = 0; i < lines.size(); ++i)
    if (std::regex_search(lines[i], located)) {
      std::string text;
      for (size_t k = i; k < lines.size() && k < i + 3; ++k) text += (k > i ? "\n" : "") + lines[k];
      return text;
    }
  return lines.empty() ? std::string() : lines.back();
}

}  // namespace sp
