#include "tests/golden/golden_data.h"

#include <cmath>
#include <cstdio>

#include "pipeline/hash.h"
#include "pipeline/scene_model.h"

namespace sp::golden {

namespace {

StatusOr<std::string> readText(FileSystem& fs, const std::string& path) {
  auto text = fs.readFile(path);
  if (!text.isOk()) return Status::ioError("golden: cannot read " + path);
  return text;
}

std::string format(const char* pattern, double a, double b, double c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, pattern, a, b, c);
  return buf;
}

}  // namespace

StatusOr<nlohmann::json> planDigest(FileSystem& fs, const std::string& outDir) {
  auto planText = readText(fs, joinPath(outDir, "primary/plan.json"));
  if (!planText.isOk()) return planText.status();
  auto plan = nlohmann::json::parse(*planText, nullptr, false);
  if (plan.is_discarded()) return Status::failed("golden: primary/plan.json is not JSON");
  nlohmann::json digest = nlohmann::json::object();
  digest["primary/plan.json"] = {{"sha256", sha256Hex(*planText)}};
  for (auto& actor : plan.value("actors", nlohmann::json::array()))
    for (auto& phase : actor.value("phases", nlohmann::json::array())) {
      std::string file = phase.value("file", "");
      auto text = readText(fs, joinPath(outDir, file));
      if (!text.isOk()) return text.status();
      auto j = nlohmann::json::parse(*text, nullptr, false);
      nlohmann::json stats = j.is_discarded() ? nlohmann::json::object() : j.value("stats", nlohmann::json::object());
      stats.erase("attempts");
      digest[file] = {{"sha256", sha256Hex(*text)}, {"stats", stats}};
    }
  return digest;
}

std::vector<std::string> comparePlans(const nlohmann::json& expected, const nlohmann::json& actual) {
  std::vector<std::string> diffs;
  for (auto& [file, want] : expected.items()) {
    if (!actual.contains(file)) {
      diffs.push_back(file + ": missing (the plan has fewer phases)");
      continue;
    }
    const auto& got = actual[file];
    if (want.value("sha256", "") == got.value("sha256", "")) continue;
    std::string line = file + ": checksum differs";
    auto ws = want.value("stats", nlohmann::json::object()), gs = got.value("stats", nlohmann::json::object());
    for (auto& [name, value] : ws.items())
      if (gs.contains(name) && gs[name] != value) line += "; " + name + " " + value.dump() + " -> " + gs[name].dump();
    diffs.push_back(line);
  }
  for (auto& [file, got] : actual.items())
    if (!expected.contains(file)) diffs.push_back(file + ": new (the plan has more phases)");
  return diffs;
}

namespace {

// One actor's entry: its name, its frames as [t, q...] rows, and its facing per frame when it
// turns left at some point.
StatusOr<nlohmann::json> actorDigest(const nlohmann::json& entry) {
  nlohmann::json digest = {{"actor", entry.value("actor", "")}, {"frames", nlohmann::json::array()}};
  std::vector<int> facings;
  bool turns = false;
  for (auto& frame : entry.value("frames", nlohmann::json::array())) {
    facings.push_back(frame.value("facing", 1));
    turns = turns || facings.back() != 1;
  }
  if (turns) digest["facing"] = facings;
  for (auto& frame : entry.value("frames", nlohmann::json::array())) {
    auto q = frame.value("q", std::vector<double>{});
    if (q.size() != static_cast<size_t>(kDof)) return Status::failed("golden: a motion.json frame lacks 12 values");
    std::vector<double> row{frame.value("t", 0.0)};
    row.insert(row.end(), q.begin(), q.end());
    digest["frames"].push_back(row);
  }
  return digest;
}

std::vector<std::string> compareActor(const nlohmann::json& expected, const nlohmann::json& actual,
                                      const MotionTolerance& tolerance) {
  std::vector<std::string> diffs;
  const auto& want = expected.at("frames");
  const auto& got = actual.at("frames");
  if (want.size() != got.size())
    diffs.push_back("frame count " + std::to_string(want.size()) + " -> " + std::to_string(got.size()));
  size_t frames = std::min(want.size(), got.size());
  const std::vector<int> none;
  const auto wantFacing = expected.value("facing", none), gotFacing = actual.value("facing", none);
  if (wantFacing != gotFacing) {
    size_t at = 0;
    while (at < wantFacing.size() && at < gotFacing.size() && wantFacing[at] == gotFacing[at]) ++at;
    diffs.push_back("facing differs from frame " + std::to_string(at + 1) +
                    (wantFacing.empty() ? " (the puppet never turned before)" : gotFacing.empty() ? " (the puppet no longer turns)" : ""));
  }
  for (size_t entry = 0; entry <= static_cast<size_t>(kDof); ++entry) {
    double limit = entry == 0 ? tolerance.time : entry <= 2 ? tolerance.position : tolerance.angle;
    double worst = 0;
    size_t worstFrame = 0;
    for (size_t f = 0; f < frames; ++f) {
      double d = std::fabs(want[f][entry].get<double>() - got[f][entry].get<double>());
      if (d > worst) worst = d, worstFrame = f;
    }
    if (worst > limit) {
      std::string name = entry == 0 ? "t" : configEntryName(static_cast<int>(entry - 1));
      diffs.push_back(name + ": off by up to " + format("%.6g (frame %.0f; tolerance %.1g)", worst,
                                                         static_cast<double>(worstFrame + 1), limit));
    }
  }
  return diffs;
}

}  // namespace

StatusOr<nlohmann::json> motionDigest(FileSystem& fs, const std::string& outDir) {
  auto text = readText(fs, joinPath(outDir, "motion.json"));
  if (!text.isOk()) return text.status();
  auto j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded()) return Status::failed("golden: motion.json is not JSON");
  nlohmann::json digest = {{"fps", j.value("fps", 0.0)}, {"actors", nlohmann::json::array()}};
  for (auto& entry : j.value("actors", nlohmann::json::array())) {
    auto actor = actorDigest(entry);
    if (!actor.isOk()) return actor.status();
    digest["actors"].push_back(*actor);
  }
  return digest;
}

std::vector<std::string> compareMotions(const nlohmann::json& expected, const nlohmann::json& actual,
                                        const MotionTolerance& tolerance) {
  std::vector<std::string> diffs;
  const auto none = nlohmann::json::array();
  const auto& want = expected.contains("actors") ? expected.at("actors") : none;
  const auto& got = actual.contains("actors") ? actual.at("actors") : none;
  if (want.size() != got.size())
    diffs.push_back("actor count " + std::to_string(want.size()) + " -> " + std::to_string(got.size()));
  for (size_t a = 0; a < std::min(want.size(), got.size()); ++a) {
    const std::string name = want[a].value("actor", "");
    if (name != got[a].value("actor", "")) diffs.push_back("actor " + std::to_string(a + 1) + " is now '" + got[a].value("actor", "") + "', was '" + name + "'");
    for (const std::string& d : compareActor(want[a], got[a], tolerance)) diffs.push_back(name + ": " + d);
  }
  return diffs;
}

}  // namespace sp::golden
