#include "serve/serve_server.h"

#include <httplib.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "pipeline/file_system.h"
#include "pipeline/interrupt.h"
#include "pipeline/stage_engine.h"
#include "serve/build_runner.h"
#include "serve/file_watcher.h"
#include "serve/serve_page.h"
#include "serve/served_path.h"

namespace sp {

namespace {

// What the builds have come to, shared by the build loop and the HTTP threads.
class ServeState {
 public:
  // Records a finished build (or one that started: `building`).
  void update(const std::function<void(nlohmann::json&)>& change) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      change(status_);
      ++version_;
    }
    changed_.notify_all();
  }
  // The status and its version.
  std::pair<std::string, long> snapshot() {
    std::lock_guard<std::mutex> lock(mutex_);
    return {status_.dump(), version_};
  }
  // Waits up to `ms` for a version after `seen`; the newest status and version.
  std::pair<std::string, long> waitAfter(long seen, int ms) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::milliseconds(ms), [&] { return version_ != seen || stopping_; });
    return {status_.dump(), version_};
  }
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
  }
  bool stopping() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopping_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  nlohmann::json status_ = {{"builds", 0}, {"ok", false}, {"error", ""}, {"stages", nlohmann::json::object()},
                            {"building", false}, {"reran", nlohmann::json::array()}};
  long version_ = 0;
  bool stopping_ = false;
};

bool isLoopback(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1" || address.rfind("::ffff:127.", 0) == 0;
}

const char* contentType(const std::string& path) {
  auto ends = [&](const char* e) {
    std::string s(e);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (ends(".mp4")) return "video/mp4";
  if (ends(".png")) return "image/png";
  if (ends(".json")) return "application/json";
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".vtt")) return "text/vtt; charset=utf-8";
  if (ends(".wav")) return "audio/wav";
  return "text/plain; charset=utf-8";
}

// The scene file and every file the last successful parse read (its stamp's deps).
std::vector<std::string> filesTheBuildRead(const ServeOptions& options) {
  std::vector<std::string> files{options.scene};
  RealFileSystem fs;
  if (auto stamp = StageEngine::readStamp(fs, options.sceneOut, "parse"))
    for (auto& [path, hash] : stamp->deps) files.push_back(path);
  return files;
}

std::vector<std::string> buildArgs(const ServeOptions& options) {
  std::vector<std::string> args{options.program, "build", options.scene, "--out", options.out};
  if (options.jobs > 0) args.insert(args.end(), {"-j", std::to_string(options.jobs)});
  return args;
}

void addRoutes(httplib::Server& server, const ServeOptions& options, ServeState& state) {
  server.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (isLoopback(req.remote_addr)) return httplib::Server::HandlerResponse::Unhandled;
    res.status = 403;
    res.set_content("shadowplay serve answers only this machine\n", "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  });
  server.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(servePageHtml(), "text/html; charset=utf-8");
  });
  server.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  server.Get("/status.json", [&state](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(state.snapshot().first, "application/json");
  });
  server.Get("/events", [&state](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    auto seen = std::make_shared<long>(-1);
    res.set_chunked_content_provider("text/event-stream", [&state, seen](size_t, httplib::DataSink& sink) {
      if (state.stopping()) return false;
      auto [status, version] = state.waitAfter(*seen, 1000);
      std::string message = version != *seen ? "data: " + status + "\n\n" : ": still here\n\n";
      *seen = version;
      return sink.write(message.data(), message.size());
    });
  });
  server.Get(R"(/files/(.+))", [&options](const httplib::Request& req, httplib::Response& res) {
    auto path = servedPath(options.sceneOut, req.matches[1]);
    if (!path) {
      res.status = 404;
      res.set_content("not found\n", "text/plain");
      return;
    }
    RealFileSystem fs;
    auto bytes = fs.readFile(*path);
    if (!bytes.isOk()) {
      res.status = 404;
      return;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(std::move(*bytes), contentType(*path));
  });
}

}  // namespace

BuildLogSummary summarizeBuildLog(const std::string& log) {
  BuildLogSummary summary{nlohmann::json::object(), nlohmann::json::array()};
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '\t') continue;
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, '\t');) fields.push_back(cell);
    if (fields.size() < 3 || (fields[1] != "ran" && fields[1] != "cached")) continue;
    const bool ran = fields[1] == "ran";
    summary.stages[fields[0]] = {
        {"ran", ran}, {"seconds", std::atof(fields[2].c_str())}, {"reason", fields.size() > 3 ? fields[3] : ""}};
    if (ran) summary.reran.push_back(fields[0]);
  }
  return summary;
}

Status runServe(const ServeOptions& options, const std::function<void(const std::string&)>& say) {
  FileWatcher watcher;
  if (!watcher.ok()) return Status::failed("serve: cannot watch files (inotify): " + std::string(std::strerror(errno)));
  ServeState state;
  httplib::Server server;
  addRoutes(server, options, state);
  int port = options.port;
  if (port == 0) {
    port = server.bind_to_any_port("127.0.0.1");
    if (port < 0) return Status::failed("serve: cannot listen on 127.0.0.1");
  } else if (!server.bind_to_port("127.0.0.1", port)) {
    return Status::failed("serve: cannot listen on 127.0.0.1:" + std::to_string(port) + " (in use? try --port 0)");
  }
  std::thread http([&server] { server.listen_after_bind(); });
  say("serving " + options.scene + " at http://127.0.0.1:" + std::to_string(port) + "/ (Ctrl-C stops)");

  watcher.watch(filesTheBuildRead(options));
  int builds = 0;  // finished builds
  bool pending = true;
  while (!interruptRequested()) {
    if (!pending) {
      if (watcher.waitForChange(200)) pending = true;
      continue;
    }
    state.update([](nlohmann::json& s) { s["building"] = true; });
    bool newer = false;
    BuildRun run = runChildBuild(buildArgs(options), [&] {
      if (interruptRequested()) return true;
      if (watcher.waitForChange(0)) newer = true;
      return newer;
    });
    if (interruptRequested()) break;
    if (run.cancelled) {
      say("a newer save came during the build: it was stopped; building again");
      continue;
    }
    pending = false;
    RealFileSystem fs;
    auto log = fs.readFile(options.sceneOut + "/build.log");
    const BuildLogSummary summary = summarizeBuildLog(log.isOk() ? *log : "");
    const bool ok = run.exitCode == 0;
    const std::string error = ok ? "" : buildErrorText(run.err);
    ++builds;
    state.update([&](nlohmann::json& s) {
      s["builds"] = builds;
      s["ok"] = ok;
      s["error"] = error;
      s["building"] = false;
      s["stages"] = summary.stages;
      s["reran"] = summary.reran;
    });
    say("build " + std::to_string(builds) + (ok ? ": ok" : ": failed (the last good film stays on the page)\n" + error));
    watcher.watch(filesTheBuildRead(options));
  }
  state.stop();
  server.stop();
  http.join();
  return Status::interrupted("serve: stopped");
}

}  // namespace sp
