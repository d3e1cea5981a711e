#include "stages/primary/experiments.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "pipeline/opencv_io.h"
#include "stages/primary/keyframe_poses.h"
#include "stages/primary/periodicity.h"
#include "stages/primary/phase_planner.h"

namespace sp {

namespace {

constexpr size_t kJoint5 = static_cast<size_t>(configIndexOfJoint(5));

// The scene's first actor with its world, ready to plan.
struct Setup {
  Scene scene;
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<ConfigurationValidator> validator;
  std::vector<Configuration> poses;
};

StatusOr<std::shared_ptr<Setup>> loadSetup(FileSystem& fs, const Scene& scene) {
  const std::string& sceneFile = scene.file;
  if (scene.actors.empty()) return Status::badInput(sceneFile + ": error: the scene has no actor");
  auto setup = std::make_shared<Setup>();
  setup->scene = scene;
  const Actor& actor = setup->scene.actors[0];
  setup->world = std::make_unique<CollisionWorld>(setup->scene, actor.layer, actor.puppet);
  setup->validator = std::make_unique<ConfigurationValidator>(*setup->world, setup->scene.screen.size);
  setup->poses = resolveKeyFrames(actor);
  auto sceneText = fs.readFile(sceneFile);
  SP_RETURN_IF_ERROR(
      checkKeyFrames(actor, setup->poses, *setup->validator, sceneFile, sceneText.isOk() ? *sceneText : ""));
  return setup;
}

// Plans through the given key poses; empty when a phase fails.
std::vector<Waypoint> planThrough(const Setup& setup, const std::vector<Configuration>& poses, PlannerKind kind,
                                  unsigned long long seed) {
  std::vector<Waypoint> path;
  for (size_t k = 0; k + 1 < poses.size(); ++k) {
    PhaseRequest r;
    r.validator = setup.validator.get();
    r.pattern = SwingPattern::fromScene(setup.scene.patternOf(setup.scene.actors.front()));
    r.settings = setup.scene.planner;
    r.settings.seed = seed;
    r.kind = kind;
    r.start = poses[k];
    r.goal = poses[k + 1];
    r.phase = static_cast<int>(k);
    PhasePlan plan = planPhase(r);
    if (plan.outcome != PhaseOutcome::kSolved) return {};
    path.insert(path.end(), plan.waypoints.begin() + (path.empty() ? 0 : 1), plan.waypoints.end());
  }
  return path;
}

// The path resampled uniformly along its configuration-space length, at least n states.
std::vector<Configuration> interpolatePath(const std::vector<Waypoint>& path, size_t n) {
  std::vector<double> s{0};
  for (size_t i = 1; i < path.size(); ++i) {
    double d = 0;
    for (size_t k = 0; k < kDof; ++k) d += std::pow(path[i].q[k] - path[i - 1].q[k], 2);
    s.push_back(s.back() + std::sqrt(d));
  }
  n = std::max(n, path.size());
  std::vector<Configuration> out;
  size_t seg = 1;
  for (size_t i = 0; i < n; ++i) {
    double at = s.back() * static_cast<double>(i) / static_cast<double>(n - 1);
    while (seg + 1 < path.size() && s[seg] < at) ++seg;
    double span = s[seg] - s[seg - 1];
    double f = span > 0 ? std::clamp((at - s[seg - 1]) / span, 0.0, 1.0) : 1.0;
    Configuration q{};
    for (size_t k = 0; k < kDof; ++k) q[k] = path[seg - 1].q[k] + f * (path[seg].q[k] - path[seg - 1].q[k]);
    out.push_back(q);
  }
  return out;
}

// Joint track of a dim along the pelvis's travel.
JointTrack trackOf(const std::vector<Configuration>& states, size_t dim) {
  JointTrack t;
  for (size_t i = 0; i < states.size(); ++i) {
    double step = i == 0 ? 0 : std::hypot(states[i][0] - states[i - 1][0], states[i][1] - states[i - 1][1]);
    t.s.push_back(i == 0 ? 0 : t.s.back() + step);
    t.value.push_back(states[i][dim]);
  }
  return t;
}

// Seven key poses: the two of the scene and five between them that set the swing extremes.
std::vector<Configuration> sevenKeyPoses(const Setup& setup) {
  const Configuration& first = setup.poses.front();
  const Configuration& last = setup.poses.back();
  std::vector<Configuration> poses{first};
  const auto& groups = setup.scene.patternOf(setup.scene.actors.front()).groups;
  for (int i = 1; i <= 5; ++i) {
    double f = i / 6.0;
    Configuration q = first;
    q[0] = first[0] + f * (last[0] - first[0]);
    q[1] = first[1] + f * (last[1] - first[1]);
    for (size_t g = 0; g < groups.size(); ++g) {
      bool high = (i % 2 == 1) == groups[g].startForward;  // alternate extremes, arms in opposition
      for (size_t k = 0; k < groups[g].joints.size(); ++k) {
        auto [lo, hi] = groups[g].limits[k];
        q[static_cast<size_t>(configIndexOfJoint(groups[g].joints[k]))] = high ? hi : lo;
      }
    }
    // Lift the key frame until it clears the scenery (the bridge's hump), with a small margin.
    while (!setup.validator->valid(q) && q[1] < setup.scene.screen.size.y()) q[1] += 0.01;
    q[1] = std::min(q[1] + 0.02, setup.scene.screen.size.y());
    poses.push_back(q);
  }
  poses.push_back(last);
  return poses;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Draws each experiment's joint-5 curves (every seed) in its own panel.
void drawPlot(const std::string& path, const std::vector<std::string>& names,
              const std::vector<std::vector<std::vector<Configuration>>>& runs, double xMin, double xMax,
              double yMin, double yMax) {
  const int w = 1200, panel = 300, left = 70, right = 20, top = 30, bottom = 40;
  cv::Mat image(panel * static_cast<int>(names.size()), w, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar colours[] = {{60, 60, 200}, {40, 140, 40}, {200, 90, 30}};
  for (size_t e = 0; e < names.size(); ++e) {
    int y0 = panel * static_cast<int>(e);
    auto px = [&](double x) { return left + static_cast<int>((x - xMin) / (xMax - xMin) * (w - left - right)); };
    auto py = [&](double v) {
      return y0 + top + static_cast<int>((yMax - v) / (yMax - yMin) * (panel - top - bottom));
    };
    cv::rectangle(image, {left, y0 + top}, {w - right, y0 + panel - bottom}, cv::Scalar(0, 0, 0), 1);
    cv::line(image, {left, py(0)}, {w - right, py(0)}, cv::Scalar(200, 200, 200), 1);
    cv::putText(image, names[e] + "  (joint 5, rad, vs pelvis x, m)", {left + 6, y0 + 22}, cv::FONT_HERSHEY_SIMPLEX,
                0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    for (double t = std::ceil(xMin * 2) / 2; t <= xMax; t += 0.5) {
      cv::putText(image, cv::format("%.1f", t), {px(t) - 10, y0 + panel - bottom + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    for (double v : {yMin, 0.0, yMax})
      cv::putText(image, cv::format("%.2f", v), {8, py(v) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
                  cv::LINE_AA);
    for (size_t r = 0; r < runs[e].size(); ++r) {
      std::vector<cv::Point> pts;
      for (auto& q : runs[e][r]) pts.emplace_back(px(q[0]), py(q[kJoint5]));
      cv::Scalar c = colours[e % 3];
      if (r != 0) c = cv::Scalar(255 - (255 - c[0]) / 4, 255 - (255 - c[1]) / 4, 255 - (255 - c[2]) / 4);
      cv::polylines(image, pts, false, c, r == 0 ? 2 : 1, cv::LINE_AA);
    }
  }
  opencv_io::imwrite(path, image);
}

}  // namespace

Status runFig8Experiment(FileSystem& fs, const Scene& scene, const Fig8Options& options,
                         std::string& report) {
  const std::string& sceneFile = scene.file;
  auto loaded = loadSetup(fs, scene);
  if (!loaded.isOk()) return loaded.status();
  const Setup& setup = **loaded;
  const std::vector<std::string> names{"plain-2", "plain-7", "biased-2"};
  const std::vector<Configuration> two{setup.poses.front(), setup.poses.back()};
  const std::vector<Configuration> seven = sevenKeyPoses(setup);
  for (size_t i = 1; i + 1 < seven.size(); ++i)
    if (!setup.validator->valid(seven[i]))
      return Status::failed("fig8: could not place added key frame " + std::to_string(i + 1) + " clear of the scenery");

  std::ostringstream csv;
  csv << "experiment,seed,x,joint5\n";
  std::vector<std::vector<std::vector<Configuration>>> runs(names.size());
  std::ostringstream out;
  out << "fig8 on " << sceneFile << ": joint 5 along the path, " << options.seeds << " seeds per experiment\n";
  out << "pattern pace: one full swing per " << setup.scene.patternOf(setup.scene.actors.front()).stride << " m = "
      << 1.0 / setup.scene.patternOf(setup.scene.actors.front()).stride << " cycles/m\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-9s %7s %10s %13s %11s %10s %9s %9s %10s\n", "exp", "solved", "cycles/m",
                "dominant c/m", "power share", "amplitude", "periodic", "acf peak", "acf >= 0.5");
  out << line;
  double xMin = 1e9, xMax = -1e9, yMin = 0, yMax = 0;
  for (size_t e = 0; e < names.size(); ++e) {
    PlannerKind kind = e == 2 ? PlannerKind::kBiased : PlannerKind::kPlain;
    const auto& poses = e == 1 ? seven : two;
    std::vector<double> cycles, dominant, share, amplitude, acfPeak;
    int solved = 0, periodic = 0, acfPeriodic = 0;
    for (int seed = 0; seed < options.seeds; ++seed) {
      auto path = planThrough(setup, poses, kind, setup.scene.planner.seed + static_cast<unsigned>(seed));
      if (path.empty()) continue;
      ++solved;
      auto states = interpolatePath(path, 200);
      for (auto& q : states) {
        char row[128];
        std::snprintf(row, sizeof row, "%s,%d,%.6f,%.6f\n", names[e].c_str(), seed, q[0], q[kJoint5]);
        csv << row;
        xMin = std::min(xMin, q[0]);
        xMax = std::max(xMax, q[0]);
        yMin = std::min(yMin, q[kJoint5]);
        yMax = std::max(yMax, q[kJoint5]);
      }
      Periodicity p = measurePeriodicity(trackOf(states, kJoint5));
      cycles.push_back(p.cyclesPerMetre);
      dominant.push_back(p.dominantPerMetre);
      share.push_back(p.powerShare);
      amplitude.push_back(p.amplitude * 180 / M_PI);
      periodic += p.periodic() ? 1 : 0;
      std::vector<double> joint5;
      for (auto& q : states) joint5.push_back(q[kJoint5]);
      AutocorrelationPeak acf = autocorrelationPeak(joint5);
      acfPeak.push_back(acf.peak);
      acfPeriodic += acf.periodic() ? 1 : 0;
      runs[e].push_back(std::move(states));
    }
    std::snprintf(line, sizeof line, "%-9s %3d/%-3d %10.2f %13.2f %11.2f %8.1f d %5d/%-3d %9.2f %7d/%d\n",
                  names[e].c_str(), solved, options.seeds, median(cycles), median(dominant), median(share),
                  median(amplitude), periodic, solved, median(acfPeak), acfPeriodic, solved);
    out << line;
  }
  out << "(medians over the solved seeds; cycles/m counts swings of at least 0.1 rad per metre of pelvis travel;\n"
         " power share is the detrended signal's power in its strongest spectral line +-1 bin; periodic = at least\n"
         " 2 cycles over the path, a power share of at least 0.4 and an amplitude of at least 0.1 rad;\n"
         " acf peak: the normalised autocorrelation of joint 5 over the path index (the csv's rows), its first\n"
         " peak after its first zero crossing; acf >= 0.5 counts as periodic)\n";
  const std::string dir = joinPath(joinPath(options.outDir, fileStem(sceneFile)), "fig8");
  SP_RETURN_IF_ERROR(fs.makeDirs(dir));
  SP_RETURN_IF_ERROR(fs.writeFileAtomic(joinPath(dir, "joint5.csv"), csv.str()));
  const double pad = 0.05 * (yMax - yMin + 1e-6);
  drawPlot(joinPath(dir, "joint5.png"), names, runs, xMin, xMax, yMin - pad, yMax + pad);
  out << "wrote " << joinPath(dir, "joint5.csv") << " and " << joinPath(dir, "joint5.png") << "\n";
  report = out.str();
  return Status::ok();
}

Status runYieldExperiment(FileSystem& fs, const Scene& scene, const YieldOptions& options,
                          std::string& report) {
  const std::string& sceneFile = scene.file;
  auto loaded = loadSetup(fs, scene);
  if (!loaded.isOk()) return loaded.status();
  const Setup& setup = **loaded;
  const SceneObject* object = nullptr;
  for (auto& o : setup.scene.objects)
    if (o.name == options.object) object = &o;
  if (!object) return Status::badInput(sceneFile + ": error: no object named '" + options.object + "'");
  std::vector<Eigen::Vector2d> corners;
  for (auto& outline : object->outlines) corners.insert(corners.end(), outline.begin(), outline.end());
  Box2 box = boundsOf(corners);
  const std::vector<Configuration> two{setup.poses.front(), setup.poses.back()};
  const size_t shoulders[] = {static_cast<size_t>(configIndexOfJoint(3)), static_cast<size_t>(configIndexOfJoint(5))};
  std::vector<double> inside, outside;
  int smaller = 0, solved = 0;
  for (int seed = 0; seed < options.seeds; ++seed) {
    auto path = planThrough(setup, two, PlannerKind::kBiased, setup.scene.planner.seed + static_cast<unsigned>(seed));
    if (path.empty()) continue;
    auto states = interpolatePath(path, 400);
    std::vector<double> in[2], out[2];
    for (auto& q : states) {
      bool isInside = q[0] >= box.min.x() && q[0] <= box.max.x() && q[1] <= box.max.y() + 0.1;
      bool isOutside = q[0] >= box.max.x() + 0.2;
      for (int k = 0; k < 2; ++k) {
        if (isInside) in[k].push_back(q[shoulders[k]]);
        if (isOutside) out[k].push_back(q[shoulders[k]]);
      }
    }
    if (in[0].size() < 4 || out[0].size() < 4) continue;
    ++solved;
    double a = 0.5 * (robustAmplitude(in[0]) + robustAmplitude(in[1])) * 180 / M_PI;
    double b = 0.5 * (robustAmplitude(out[0]) + robustAmplitude(out[1])) * 180 / M_PI;
    inside.push_back(a);
    outside.push_back(b);
    smaller += a < b ? 1 : 0;
  }
  std::ostringstream o;
  o << "swing yield on " << sceneFile << " (biased planner, " << options.seeds << " seeds, " << solved
    << " solved with states inside and outside '" << options.object << "')\n";
  char line[200];
  std::snprintf(line, sizeof line,
                "shoulder swing amplitude (half the 5-95%% range, mean of joints 3 and 5): inside %.1f deg, outside %.1f deg "
                "(medians); smaller inside in %d of %d seeds\n",
                median(inside), median(outside), smaller, solved);
  o << line;
  o << "(inside: pelvis x within the object's extent [" << box.min.x() << ", " << box.max.x()
    << "] and below its top + 0.1 m; outside: pelvis x >= " << box.max.x() + 0.2 << ")\n";
  report = o.str();
  return Status::ok();
}

}  // namespace sp
