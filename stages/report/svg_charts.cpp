#include "stages/report/svg_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sp {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"};

// Fixed-format number, so the same data gives the same bytes.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string rgb(const Eigen::Vector3d& c) {
  auto channel = [](double v) { return std::to_string(static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255))); };
  return "rgb(" + channel(c.x()) + "," + channel(c.y()) + "," + channel(c.z()) + ")";
}

double degrees(double rad) { return rad * 180.0 / kPi; }

// The actor a motion is of (the first actor when none has its name).
const Actor* actorOf(const Scene& scene, const std::string& name) {
  for (const Actor& a : scene.actors)
    if (a.name == name) return &a;
  return scene.actors.empty() ? nullptr : &scene.actors.front();
}

// The swing pattern of the actor named `name`.
const MotionPattern& patternOfActor(const Scene& scene, const std::string& name) {
  const Actor* actor = actorOf(scene, name);
  return actor ? scene.patternOf(*actor) : scene.pattern;
}

// The arm limits of a joint from the swing groups, if any.
bool jointLimits(const MotionPattern& pattern, int joint, std::pair<double, double>& limits) {
  for (auto& g : pattern.groups)
    for (size_t i = 0; i < g.joints.size() && i < g.limits.size(); ++i)
      if (g.joints[i] == joint) {
        limits = g.limits[i];
        return true;
      }
  return false;
}

}  // namespace

std::string escapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<int> armJoints(const Scene& scene) { return armJoints(scene.pattern); }

std::vector<int> armJoints(const MotionPattern& pattern) {
  std::vector<int> joints;
  for (auto& g : pattern.groups)
    for (int j : g.joints)
      if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
  if (joints.empty()) joints = {3, 4, 5, 6};
  return joints;
}

std::string waveformSvg(const std::vector<double>& peaks, double seconds, double t0, double t1,
                        const std::vector<Caption>& captions) {
  const double width = 760, height = 110, left = 56, right = 110, top = 8, bottom = 24;  // as jointPlotSvg
  const double plotW = width - left - right, plotH = height - top - bottom, mid = top + plotH / 2;
  if (t1 <= t0) t1 = t0 + 1;
  auto x = [&](double t) { return left + (std::clamp(t, t0, t1) - t0) / (t1 - t0) * plotW; };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart waveform\" viewBox=\"0 0 " << width << " " << height
    << "\" width=\"" << width << "\" height=\"" << height << "\" role=\"img\" aria-label=\"soundtrack waveform\">\n";
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << plotW << "\" height=\"" << plotH
    << "\" fill=\"#fffdf8\" stroke=\"#999\"/>\n";
  for (auto& c : captions)
    s << "<rect class=\"caption-span\" x=\"" << num(x(c.start)) << "\" y=\"" << top << "\" width=\""
      << num(x(c.end) - x(c.start)) << "\" height=\"" << plotH << "\" fill=\"#f3e3b5\" opacity=\"0.7\"><title>"
      << escapeXml(c.text) << "</title></rect>\n";
  s << "<line x1=\"" << left << "\" x2=\"" << num(left + plotW) << "\" y1=\"" << num(mid) << "\" y2=\"" << num(mid)
    << "\" stroke=\"#ccc\"/>\n";
  // One closed outline: the peaks above the middle line, mirrored below it.
  s << "<path class=\"wave\" fill=\"#4a6fa5\" stroke=\"none\" d=\"";
  const size_t n = peaks.size();
  for (size_t i = 0; i < n; ++i) {
    double t = seconds * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    s << (i ? "L" : "M") << num(x(t)) << "," << num(mid - std::min(1.0, peaks[i]) * plotH / 2) << " ";
  }
  for (size_t i = n; i-- > 0;) {
    double t = seconds * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    s << "L" << num(x(t)) << "," << num(mid + std::min(1.0, peaks[i]) * plotH / 2) << " ";
  }
  s << "Z\"/>\n";
  double tick = (t1 - t0) > 20 ? 5 : 1;
  for (double t = std::ceil(t0 / tick) * tick; t <= t1 + 1e-9; t += tick)
    s << "<text x=\"" << num(x(t)) << "\" y=\"" << num(top + plotH + 16) << "\" text-anchor=\"middle\" font-size=\"11\">"
      << num(t).substr(0, num(t).size() - 3) << "</text>\n";
  s << "<text x=\"" << num(left + plotW + 8) << "\" y=\"" << num(mid + 4) << "\" font-size=\"11\">sound</text>\n";
  s << "</svg>\n";
  return s.str();
}

std::string jointPlotSvg(const Scene& scene, const ActorMotion& motion, int highlight) {
  const double width = 760, height = 300, left = 56, right = 110, top = 16, bottom = 40;
  const double plotW = width - left - right, plotH = height - top - bottom;
  const MotionPattern& pattern = patternOfActor(scene, motion.actor);
  const Actor* actor = actorOf(scene, motion.actor);
  std::vector<int> joints = armJoints(pattern);
  double t0 = motion.frames.empty() ? 0 : motion.frames.front().t;
  double t1 = motion.frames.empty() ? 1 : motion.frames.back().t;
  if (t1 <= t0) t1 = t0 + 1;
  double lo = 0, hi = 0;
  for (auto& f : motion.frames)
    for (int j : joints) {
      double a = degrees(f.q[static_cast<size_t>(configIndexOfJoint(j))]);
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
  std::pair<double, double> limits;
  bool hasLimits = jointLimits(pattern, highlight, limits);
  if (hasLimits) {
    lo = std::min(lo, degrees(limits.first));
    hi = std::max(hi, degrees(limits.second));
  }
  lo = std::floor(lo / 10) * 10 - 5;
  hi = std::ceil(hi / 10) * 10 + 5;
  auto x = [&](double t) { return left + (t - t0) / (t1 - t0) * plotW; };
  auto y = [&](double deg) { return top + (hi - deg) / (hi - lo) * plotH; };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" viewBox=\"0 0 " << width << " " << height
    << "\" width=\"" << width << "\" height=\"" << height << "\" role=\"img\" aria-label=\"arm joint angles over time\">\n";
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << plotW << "\" height=\"" << plotH
    << "\" fill=\"#fffdf8\" stroke=\"#999\"/>\n";
  for (double d = std::ceil(lo / 10) * 10; d <= hi; d += 10) {
    s << "<line x1=\"" << left << "\" x2=\"" << num(left + plotW) << "\" y1=\"" << num(y(d)) << "\" y2=\"" << num(y(d))
      << "\" stroke=\"#eee\"/><text x=\"" << left - 6 << "\" y=\"" << num(y(d) + 4)
      << "\" text-anchor=\"end\" font-size=\"11\">" << num(d).substr(0, num(d).size() - 3) << "</text>\n";
  }
  double tick = (t1 - t0) > 20 ? 5 : 1;
  for (double t = std::ceil(t0 / tick) * tick; t <= t1 + 1e-9; t += tick)
    s << "<text x=\"" << num(x(t)) << "\" y=\"" << num(top + plotH + 16) << "\" text-anchor=\"middle\" font-size=\"11\">"
      << num(t).substr(0, num(t).size() - 3) << "</text>\n";
  s << "<text x=\"" << num(left + plotW / 2) << "\" y=\"" << height - 4 << "\" text-anchor=\"middle\" font-size=\"12\">time (s)</text>\n";
  s << "<text x=\"14\" y=\"" << num(top + plotH / 2) << "\" font-size=\"12\" transform=\"rotate(-90 14 "
    << num(top + plotH / 2) << ")\" text-anchor=\"middle\">angle (deg)</text>\n";
  if (actor)
    for (auto& k : actor->keyframes)
      s << "<line class=\"keyframe\" x1=\"" << num(x(k.time)) << "\" x2=\"" << num(x(k.time)) << "\" y1=\"" << top
        << "\" y2=\"" << num(top + plotH) << "\" stroke=\"#555\" stroke-dasharray=\"2 3\"/>\n";
  if (hasLimits)
    for (double limit : {limits.first, limits.second})
      s << "<line x1=\"" << left << "\" x2=\"" << num(left + plotW) << "\" y1=\"" << num(y(degrees(limit)))
        << "\" y2=\"" << num(y(degrees(limit))) << "\" stroke=\"#d62728\" stroke-dasharray=\"6 4\" stroke-width=\"1\"/>\n";
  for (size_t n = 0; n < joints.size(); ++n) {
    int j = joints[n];
    const char* colour = kPalette[n % (sizeof kPalette / sizeof *kPalette)];
    bool bold = j == highlight;
    s << "<polyline class=\"joint joint-" << j << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
      << (bold ? 2.5 : 1.2) << "\" points=\"";
    for (auto& f : motion.frames)
      s << num(x(f.t)) << "," << num(y(degrees(f.q[static_cast<size_t>(configIndexOfJoint(j))]))) << " ";
    s << "\"/>\n";
    double ly = top + 14 + 18 * static_cast<double>(n);
    s << "<line x1=\"" << num(left + plotW + 12) << "\" x2=\"" << num(left + plotW + 36) << "\" y1=\"" << num(ly - 4)
      << "\" y2=\"" << num(ly - 4) << "\" stroke=\"" << colour << "\" stroke-width=\"" << (bold ? 2.5 : 1.2)
      << "\"/><text x=\"" << num(left + plotW + 42) << "\" y=\"" << num(ly) << "\" font-size=\"12\""
      << (bold ? " font-weight=\"bold\"" : "") << ">joint " << j << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string pelvisPathSvg(const Scene& scene, const std::vector<ActorMotion>& motions) {
  const double width = 760;
  double worldW = std::max(scene.screen.size.x(), 1e-6), worldH = std::max(scene.screen.size.y(), 1e-6);
  const double scale = width / worldW, height = worldH * scale;
  auto px = [&](double wx) { return num(wx * scale); };
  auto py = [&](double wy) { return num(height - wy * scale); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" viewBox=\"0 0 " << width << " " << num(height)
    << "\" width=\"" << width << "\" height=\"" << num(height) << "\" role=\"img\" aria-label=\"pelvis path over the scene\">\n";
  s << "<rect width=\"" << width << "\" height=\"" << num(height) << "\" fill=\"#f6e7c8\" stroke=\"#999\"/>\n";
  std::vector<const SceneObject*> objects;
  for (auto& o : scene.objects) objects.push_back(&o);
  auto depthOf = [&](const SceneObject* o) {
    const Layer* layer = scene.findLayer(o->layer);
    return layer ? layer->depth : 0.0;
  };
  std::stable_sort(objects.begin(), objects.end(), [&](const SceneObject* a, const SceneObject* b) {
    if (depthOf(a) != depthOf(b)) return depthOf(a) > depthOf(b);
    return a->drawOrder < b->drawOrder;
  });
  for (auto* o : objects)
    for (auto& outline : o->outlines) {
      s << "<polygon class=\"object\" fill=\"" << rgb(o->colour) << "\" fill-opacity=\"" << num(o->opacity)
        << "\" points=\"";
      for (auto& p : outline) s << px(p.x()) << "," << py(p.y()) << " ";
      s << "\"><title>" << escapeXml(o->name + " (" + o->layer + ")") << "</title></polygon>\n";
    }
  const char* const pathColours[] = {"#c00000", "#1f4fb4", "#2c7a2c", "#8a4fa8"};
  for (size_t m = 0; m < motions.size(); ++m) {
    if (motions[m].frames.empty()) continue;
    s << "<polyline class=\"pelvis-path\" data-actor=\"" << escapeXml(motions[m].actor) << "\" fill=\"none\" stroke=\""
      << pathColours[m % 4] << "\" stroke-width=\"2\" points=\"";
    for (auto& f : motions[m].frames) s << px(f.q[0]) << "," << py(f.q[1]) << " ";
    s << "\"><title>" << escapeXml(motions[m].actor) << "</title></polyline>\n";
  }
  for (size_t a = 0; a < scene.actors.size(); ++a) {
    int n = 0;
    const std::string label = scene.actors.size() > 1 ? scene.actors[a].name + ", " : "";
    for (auto& k : scene.actors[a].keyframes) {
      ++n;
      if (!k.q[0] || !k.q[1]) continue;
      s << "<circle class=\"keyframe\" cx=\"" << px(*k.q[0]) << "\" cy=\"" << py(*k.q[1])
        << "\" r=\"7\" fill=\"#fff\" stroke=\"" << (scene.actors.size() > 1 ? pathColours[a % 4] : "#000")
        << "\" stroke-width=\"2\"><title>" << escapeXml(label) << "key frame " << n << ", t = " << num(k.time)
        << " s</title></circle><text x=\"" << px(*k.q[0]) << "\" y=\"" << num(height - *k.q[1] * scale + 4)
        << "\" text-anchor=\"middle\" font-size=\"10\" font-weight=\"bold\">" << n << "</text>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace sp
