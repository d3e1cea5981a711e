#include "tests/golden/golden_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "pipeline/file_system.h"

namespace sp::golden {

std::vector<long> goldenFrameIndices(const Scene& scene, long frameCount) {
  std::vector<long> picks;
  auto add = [&](double t) {
    long i = std::lround(t * scene.screen.fps);
    if (i >= 0 && i < frameCount) picks.push_back(i);
  };
  for (auto& actor : scene.actors)
    for (size_t k = 0; k < actor.keyframes.size(); ++k) {
      add(actor.keyframes[k].time);
      if (k + 1 < actor.keyframes.size()) add(0.5 * (actor.keyframes[k].time + actor.keyframes[k + 1].time));
    }
  std::sort(picks.begin(), picks.end());
  picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
  return picks;
}

StatusOr<std::string> writeFailurePage(FileSystem& fs, const std::string& dir, const std::string& scene,
                                       const std::vector<FrameFailure>& failures, const CompareTolerance& tolerance) {
  std::ostringstream h;
  char line[256];
  h << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>golden failures: " << scene
    << "</title><style>body{font-family:sans-serif}figure{display:inline-block;margin:4px}img{width:320px;"
       "image-rendering:pixelated;border:1px solid #888}</style></head><body><h1>golden frames of "
    << scene << " outside tolerance</h1>\n";
  std::snprintf(line, sizeof line, "<p>tolerance: PSNR &ge; %.1f dB, SSIM &ge; %.4f, at most %.3f%% of pixels off by more than %d</p>\n",
                tolerance.minPsnr, tolerance.minSsim, 100 * tolerance.maxShareOver, tolerance.threshold);
  h << line;
  for (auto& f : failures) {
    std::string stem = f.frame.substr(0, f.frame.find('.'));
    if (!f.problem.empty()) {
      h << "<h2>" << f.frame << ": " << f.problem << "</h2>\n";
    } else {
      std::snprintf(line, sizeof line, "<h2>%s: PSNR %.2f dB, SSIM %.5f, max channel diff %d, %.3f%% of pixels over</h2>\n",
                    f.frame.c_str(), f.diff.psnr, f.diff.ssim, f.diff.maxChannelDiff, 100 * f.diff.shareOver);
      h << line;
    }
    for (const char* kind : {"expected", "actual", "diff"})
      h << "<figure><img src=\"" << stem << "-" << kind << ".png\" alt=\"" << kind << "\"><figcaption>" << kind
        << "</figcaption></figure>";
    h << "\n";
  }
  h << "</body></html>\n";
  std::string page = joinPath(dir, "index.html");
  SP_RETURN_IF_ERROR(fs.writeFileAtomic(page, h.str()));
  return page;
}

}  // namespace sp::golden
