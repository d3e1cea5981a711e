#include "stages/secondary/path_smoothing.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "motion/seeded_sampler.h"
#include "stages/secondary/ompl_space.h"

namespace sp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string smoothingLevelName(SmoothingLevel level) {
  switch (level) {
    case SmoothingLevel::kShortcutAndSpline: return "shortcut+bspline";
    case SmoothingLevel::kShortcut: return "shortcut";
    case SmoothingLevel::kNone: return "none";
  }
  return "none";
}

std::vector<Configuration> smoothPath(const std::vector<Configuration>& path, const ConfigurationValidator& validator,
                                      SmoothingLevel level, std::uint32_t seed, double resolution) {
  if (level == SmoothingLevel::kNone || path.size() < 3) return path;
  prepareOmpl();
  auto si = makeSecondarySpace(validator, resolution);
  og::PathGeometric geometric(si);
  ob::State* scratch = si->allocState();
  for (auto& q : path) {
    setState(q, scratch);
    geometric.append(scratch);
  }
  si->freeState(scratch);

  SeededSimplifier simplifier(si, seed);
  simplifier.reduceVertices(geometric);
  simplifier.shortcutPath(geometric);
  simplifier.reduceVertices(geometric);
  if (level == SmoothingLevel::kShortcutAndSpline) simplifier.smoothBSpline(geometric, 4);

  std::vector<Configuration> out;
  for (size_t k = 0; k < geometric.getStateCount(); ++k) out.push_back(configurationOf(geometric.getState(k)));
  out.front() = path.front();  // the key frames stay exactly where they were
  out.back() = path.back();
  return out;
}

}  // namespace sp
