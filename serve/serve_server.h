// `shadowplay serve`: builds a scene, watches every file the build read, rebuilds on save
// (cancelling a build that a newer save made stale), and serves the result to a browser on
// 127.0.0.1: the page, /status.json, /events (server-sent events) and the built files.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/status.h"

namespace sp {

// What to serve and how to build it.
struct ServeOptions {
  std::string program;     // the shadowplay executable that runs each build
  std::string scene;       // the scene file
  std::string out = "out"; // --out
  std::string sceneOut;    // the scene's own output folder (out/<scene>)
  int jobs = 0;            // -j, 0 for the build's default
  int port = 8000;         // 0 picks a free port
};

// Serves until interrupted (SIGINT/SIGTERM), then stops the build in progress and returns
// Status::interrupted. `say` gets one line per event worth telling the author (the address to
// open, each build's outcome).
Status runServe(const ServeOptions& options, const std::function<void(const std::string&)>& say);

// What build.log says of each stage.
struct BuildLogSummary {
  nlohmann::json stages;  // {"stage": {"ran": bool, "seconds": s, "reason": "..."}}
  nlohmann::json reran;   // the stages that ran, in build order
};

// Reads build.log's stage lines ("stage\tran|cached\tS s[\treason]"); other lines are skipped.
BuildLogSummary summarizeBuildLog(const std::string& log);

}  // namespace sp
