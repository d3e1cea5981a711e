// Benchmark: the biased planner vs OMPL's RRTConnect on the bridge and boiler scenes, 20 seeds
// each (or --seeds N). Prints success rate, median and max planning time, collision checks and
// path length. Run: ./build-primary/primary_bench [--seeds N]   (from the repository root)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "stages/parse/scene_parser.h"
#include "stages/primary/keyframe_poses.h"
#include "stages/primary/phase_planner.h"

using namespace sp;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double maxOf(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

}  // namespace

int main(int argc, char** argv) {
  int seeds = 20;
  bool breakdown = false;
  for (int i = 1; i < argc; ++i) {
    if (i + 1 < argc && std::strcmp(argv[i], "--seeds") == 0) seeds = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--breakdown") == 0) breakdown = true;
  }
  std::printf("%-7s %-7s %8s %10s %10s %12s %12s %12s\n", "scene", "planner", "success", "median ms", "max ms",
              "med checks", "med cs-len", "med pelvis m");
  for (const char* name : {"bridge", "boiler"}) {
    RealFileSystem fs;
    ParseDeps deps;
    std::string file = std::string("scenes/") + name + ".yaml";
    auto scene = parseSceneFile(fs, file, deps);
    if (!scene.isOk()) {
      std::fprintf(stderr, "%s\n", scene.status().message().c_str());
      return 1;
    }
    const Actor& actor = scene->actors[0];
    CollisionWorld world(*scene, actor.layer, actor.puppet);
    ConfigurationValidator validator(world, scene->screen.size);
    auto poses = resolveKeyFrames(actor);
    double biasedMedian = 0;
    for (PlannerKind kind : {PlannerKind::kBiased, PlannerKind::kPlain}) {
      std::vector<double> ms, checks, length, pelvis;
      int solved = 0;
      double sumTaken = 0, sumRefused = 0, sumNew = 0, sumConnect = 0, sumAll = 0, sumAttempts = 0, sumRuns = 0;
      double sumIter = 0, sumBiasTaken = 0, sumBiasRefused = 0, sumSkipped = 0, sumPartTests = 0, sumCertified = 0;
      for (int seed = 0; seed < seeds; ++seed) {
        auto t0 = std::chrono::steady_clock::now();
        bool ok = true;
        double c = 0, len = 0, pel = 0;
        for (size_t k = 0; k + 1 < poses.size() && ok; ++k) {
          PhaseRequest r;
          r.validator = &validator;
          r.pattern = SwingPattern::fromScene(scene->pattern);
          r.settings = scene->planner;
          r.settings.seed = scene->planner.seed + static_cast<unsigned>(seed);
          r.kind = kind;
          r.start = poses[k];
          r.goal = poses[k + 1];
          r.phase = static_cast<int>(k);
          PhasePlan plan = planPhase(r);
          ok = plan.outcome == PhaseOutcome::kSolved;
          for (auto& a : plan.attempts) {
            sumTaken += a.checksBiasTaken, sumRefused += a.checksBiasRefused, sumNew += a.checksExtendNew;
            sumConnect += a.checksConnect, sumAll += a.collisionChecks, sumIter += a.iterations;
            sumBiasTaken += a.biasTaken, sumBiasRefused += a.biasRefused, sumSkipped += a.newSkipped;
            sumPartTests += a.partTests, sumCertified += a.partsCertified;
          }
          sumAttempts += plan.attempts.size();
          if (breakdown) {
            std::fprintf(stderr, "    %s %s seed %d phase %zu:", name, plannerKindName(kind).c_str(), seed, k);
            for (auto& a : plan.attempts)
              std::fprintf(stderr, " [%s it %ld checks %ld trees %zu/%zu]", a.solved ? "ok" : "FAIL", a.iterations,
                           a.collisionChecks, a.startTree, a.goalTree);
            std::fprintf(stderr, "\n");
          }
          sumRuns += 1;
          c += static_cast<double>(plan.collisionChecks());
          len += configurationPathLength(plan.waypoints);
          pel += pelvisPathLength(plan.waypoints);
        }
        double elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ms.push_back(elapsed);
        checks.push_back(c);
        if (ok) {
          ++solved;
          length.push_back(len);
          pelvis.push_back(pel);
        }
      }
      std::printf("%-7s %-7s %5d/%-3d %10.2f %10.2f %12.0f %12.2f %12.2f\n", name, plannerKindName(kind).c_str(),
                  solved, seeds, median(ms), maxOf(ms), median(checks), median(length), median(pelvis));
      if (kind == PlannerKind::kBiased) biasedMedian = median(ms);
      else if (median(ms) > 0)
        std::printf("%-7s biased/plain median time %.2fx\n", name, biasedMedian / median(ms));
      if (breakdown)
        std::fprintf(stderr,
                     "  %s %s: checks total %.0f = Q_new' kept %.0f + Q_new' refused %.0f + Q_new %.0f + CONNECT %.0f;"
                     " iterations %.0f, attempts/phase %.2f, Q_new' kept %.0f refused %.0f, Q_new skipped %.0f;"
                     " part tests %.0f (+ %.0f proved clear)\n",
                     name, plannerKindName(kind).c_str(), sumAll, sumTaken, sumRefused, sumNew, sumConnect, sumIter,
                     sumAttempts / sumRuns, sumBiasTaken, sumBiasRefused, sumSkipped, sumPartTests, sumCertified);
    }
  }
  std::printf("(time: wall clock per scene plan incl. restarts; checks: validity checks; cs-len: configuration-space\n"
              " path length; pelvis m: pelvis track length; medians over seeds, lengths over solved seeds)\n");
  return 0;
}
