// The layering rule of docs/architecture.md, checked on the source tree: a stage's folder
// includes nothing from another stage's folder, the shared folders include no stage, and a
// stage library links no other stage library.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "../test_support.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

// The quoted includes of a source file.
std::vector<std::string> quotedIncludes(const fs::path& file) {
  static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<std::string> out;
  std::ifstream in(file);
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, include)) out.push_back(m[1]);
  return out;
}

bool isSource(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".h" || ext == ".cpp";
}

// Every break of the rule under `root`, one line each ("file: includes X").
std::vector<std::string> layeringViolations(const fs::path& root) {
  std::vector<std::string> found;
  const fs::path stages = root / "stages";
  if (fs::is_directory(stages)) {
    for (const auto& folder : fs::directory_iterator(stages)) {
      if (!folder.is_directory()) continue;
      const std::string own = folder.path().filename().string();
      for (const auto& entry : fs::recursive_directory_iterator(folder.path())) {
        if (!entry.is_regular_file()) continue;
        const std::string rel = fs::relative(entry.path(), root).string();
        if (isSource(entry.path())) {
          for (const std::string& inc : quotedIncludes(entry.path())) {
            if (inc.rfind("cli/", 0) == 0) found.push_back(rel + ": includes " + inc);
            if (inc.rfind("stages/", 0) != 0) continue;
            const std::string rest = inc.substr(7);
            // The table of every stage's run() (the registry's side of the injection, which
            // includes no stage's header) is what a stage's class calls to run.
            if (rest == "stage_runs.h") continue;
            const std::string other = rest.substr(0, rest.find('/'));
            if (rest.find('/') == std::string::npos || other != own) found.push_back(rel + ": includes " + inc);
          }
        }
        if (entry.path().filename() == "stage.cmake") {
          std::ifstream in(entry.path());
          static const std::regex link(R"(target_link_libraries\(\s*sp_stage_(\w+)([^)]*)\))");
          std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
          for (std::sregex_iterator it(text.begin(), text.end(), link), end; it != end; ++it) {
            const std::string libs = (*it)[2];
            if ((*it)[1] != own) found.push_back(rel + ": defines the library of stage " + (*it)[1].str());
            if (std::regex_search(libs, std::regex(R"(\bsp_stages?\b|\bsp_stage_\w+)")))
              found.push_back(rel + ": sp_stage_" + own + " links a stage library");
          }
        }
      }
    }
  }
  // The shared folders, lowest first: each may include only the folders below it; and serve/,
  // which meets the stages only through their files and a child `shadowplay build`.
  const std::vector<std::pair<std::string, std::vector<std::string>>> shared{
      {"pipeline", {"motion/", "formats/", "stages/", "cli/"}},
      {"motion", {"formats/", "stages/", "cli/"}},
      {"formats", {"stages/", "cli/"}},
      {"serve", {"motion/", "stages/", "cli/"}}};
  for (const auto& [folder, forbidden] : shared) {
    if (!fs::is_directory(root / folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      if (!entry.is_regular_file() || !isSource(entry.path())) continue;
      for (const std::string& inc : quotedIncludes(entry.path()))
        for (const std::string& prefix : forbidden)
          if (inc.rfind(prefix, 0) == 0)
            found.push_back(fs::relative(entry.path(), root).string() + ": includes " + inc);
    }
  }
  return found;
}

TEST(Layering, TheSourceTreeKeepsTheRule) {
  const std::vector<std::string> found = layeringViolations(sp::testing::sourceDir());
  std::string all;
  for (auto& f : found) all += f + "\n";
  EXPECT_TRUE(found.empty()) << all;
}

void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(Layering, FindsEachKindOfBreak) {
  const fs::path root = sp::testing::makeTempDir();
  writeFile(root / "stages/legs/ok.cpp", "#include \"stages/legs/leg.h\"\n#include \"motion/x.h\"\n#include <vector>\n");
  writeFile(root / "stages/legs/runs.cpp", "#include \"stages/stage_runs.h\"\n");
  writeFile(root / "stages/legs/bad.cpp", "#include \"stages/primary/collision_world.h\"\n");
  writeFile(root / "stages/report/bad.cpp", "  #  include \"stages/registry.h\"\n");
  writeFile(root / "stages/render/stage.cmake",
            "add_library(sp_stage_render STATIC a.cpp)\ntarget_link_libraries(sp_stage_render PUBLIC sp_pipeline sp_stage_legs)\n");
  writeFile(root / "motion/m.h", "#include \"formats/motion_file.h\"\n");
  writeFile(root / "pipeline/p.cpp", "#include \"pipeline/status.h\"\n");
  std::vector<std::string> found = layeringViolations(root);
  std::sort(found.begin(), found.end());
  const std::vector<std::string> expected{"motion/m.h: includes formats/motion_file.h",
                                          "stages/legs/bad.cpp: includes stages/primary/collision_world.h",
                                          "stages/render/stage.cmake: sp_stage_render links a stage library",
                                          "stages/report/bad.cpp: includes stages/registry.h"};
  EXPECT_EQ(found, expected);
  fs::remove_all(root);
}

}  // namespace
}  // namespace sp
