#include "stages/legs/cast_order.h"

#include <algorithm>
#include <map>

namespace sp {

std::vector<std::vector<size_t>> castLevels(const Scene& scene) {
  std::map<std::string, size_t> byName;
  for (size_t a = 0; a < scene.actors.size(); ++a) byName[scene.actors[a].name] = a;
  std::vector<int> level(scene.actors.size(), -1);
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t a = 0; a < scene.actors.size(); ++a) {
      if (level[a] >= 0) continue;
      int highest = -1;
      bool ready = true;
      for (const std::string& name : scene.actors[a].avoid) {
        auto it = byName.find(name);
        if (it == byName.end()) continue;
        if (level[it->second] < 0) ready = false;
        highest = std::max(highest, level[it->second]);
      }
      if (!ready) continue;
      level[a] = highest + 1;
      changed = true;
    }
  }
  const int top = level.empty() ? -1 : *std::max_element(level.begin(), level.end());
  std::vector<std::vector<size_t>> levels(static_cast<size_t>(top + 1));
  std::vector<size_t> left;
  for (size_t a = 0; a < scene.actors.size(); ++a) {
    if (level[a] < 0)
      left.push_back(a);
    else
      levels[static_cast<size_t>(level[a])].push_back(a);
  }
  if (!left.empty()) levels.push_back(left);
  return levels;
}

}  // namespace sp
