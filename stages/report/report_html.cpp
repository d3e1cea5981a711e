#include "stages/report/report_html.h"

#include <cstdio>
#include <set>
#include <sstream>

#include "stages/report/svg_charts.h"

namespace sp {

namespace {

constexpr const char* kStyle = R"(body{font-family:sans-serif;margin:24px auto;max-width:1100px;color:#222;background:#faf7f0}
h1{margin-bottom:4px}section{margin:22px 0}h2{border-bottom:1px solid #ccc;padding-bottom:4px}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}
th{background:#eee}td.name{text-align:left}.ran{color:#b35900;font-weight:bold}.cached{color:#2a7a2a}
.none{color:#999}.note{color:#666;font-style:italic}img.sheet{max-width:100%;border:1px solid #999}
#errors{color:#b00;font-weight:bold}video{max-width:100%;background:#000})";

// Captures script errors into #errors, so a headless browser's DOM shows them.
constexpr const char* kErrorCapture = R"(window.reportErrors=[];
function reportError(m){window.reportErrors.push(m);var e=document.getElementById('errors');
if(e){e.textContent='script errors: '+window.reportErrors.join('; ');e.setAttribute('data-count',window.reportErrors.length);}}
window.addEventListener('error',function(ev){reportError(ev.message||'resource failed to load')},true);)";

// Fills in the totals and marks the page loaded (and proves the script ran).
constexpr const char* kPageScript = R"(document.addEventListener('DOMContentLoaded',function(){
var rows=document.querySelectorAll('#stages tbody tr'),total=0;
rows.forEach(function(r){total+=parseFloat(r.getAttribute('data-seconds')||'0');});
document.getElementById('stage-total').textContent=total.toFixed(3);
document.body.setAttribute('data-loaded','yes');});)";

std::string fixed(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Integers without decimals, other numbers with three.
std::string statValue(double v) {
  return v == static_cast<double>(static_cast<long long>(v)) ? std::to_string(static_cast<long long>(v)) : fixed(v, 3);
}

void stagesSection(std::ostringstream& h, const ReportInputs& in) {
  h << "<section><h2>Stages</h2><table id=\"stages\"><thead><tr><th>stage</th><th>since the last report</th>"
       "<th>last run (s)</th><th>outputs</th></tr></thead><tbody>\n";
  for (auto& s : in.stages) {
    std::string state = !s.recorded ? "<span class=\"none\">no record (not built)</span>"
                        : s.ranNow  ? "<span class=\"ran\">ran</span>"
                                    : "<span class=\"cached\">cached</span>";
    h << "<tr data-seconds=\"" << fixed(s.recorded ? s.seconds : 0, 6) << "\"><td class=\"name\">" << escapeXml(s.stage)
      << "</td><td class=\"name\">" << state << "</td><td>" << (s.recorded ? fixed(s.seconds, 3) : "") << "</td><td>"
      << s.outputs.size() << "</td></tr>\n";
  }
  h << "</tbody><tfoot><tr><th>total</th><th></th><th id=\"stage-total\"></th><th></th></tr></tfoot></table>\n"
       "<p class=\"note\">Times are each stage's last run (from .stamps/); a cached stage took no time in the "
       "build that wrote this report.</p></section>\n";
}

void plannerSection(std::ostringstream& h, const ReportInputs& in) {
  h << "<section><h2>Planner statistics per phase</h2>\n";
  if (in.phases.empty()) {
    h << "<p class=\"note\">No primary phases (the primary stage has not run).</p></section>\n";
    return;
  }
  std::set<std::string> names;
  for (auto& p : in.phases)
    for (auto& [name, value] : p.numbers) names.insert(name);
  h << "<table id=\"phases\"><thead><tr><th>actor</th><th>phase</th><th>t0–t1 (s)</th><th>planner</th>";
  for (auto& n : names) h << "<th>" << escapeXml(n) << "</th>";
  h << "</tr></thead><tbody>\n";
  for (auto& p : in.phases) {
    h << "<tr><td class=\"name\">" << escapeXml(p.actor) << "</td><td>" << p.phase << "</td><td>" << fixed(p.t0, 2)
      << "–" << fixed(p.t1, 2) << "</td><td class=\"name\">" << escapeXml(p.planner) << "</td>";
    for (auto& n : names) {
      auto it = p.numbers.find(n);
      h << "<td>" << (it == p.numbers.end() ? "" : statValue(it->second)) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody></table></section>\n";
}

}  // namespace

// The captions, as the film shows them.
static void captionsSection(std::ostringstream& h, const ReportInputs& in) {
  const Scene& scene = in.scene;
  if (scene.captions.empty()) return;
  h << "<section><h2>Captions</h2>\n<p>" << scene.captions.size() << " line(s), video.captions: <code>"
    << escapeXml(scene.video.captions) << "</code>";
  if (in.captionsFile) h << "; also in <a href=\"" << escapeXml(*in.captionsFile) << "\">" << escapeXml(*in.captionsFile) << "</a>";
  h << ".</p>\n<table id=\"captions\"><thead><tr><th>from (s)</th><th>until (s)</th><th>text</th></tr></thead><tbody>\n";
  for (auto& c : scene.captions)
    h << "<tr><td>" << fixed(c.start, 2) << "</td><td>" << fixed(c.end, 2) << "</td><td lang=\"zh\" style=\"text-align:left\">" << escapeXml(c.text)
      << "</td></tr>\n";
  h << "</tbody></table></section>\n";
}

std::string reportHtml(const ReportInputs& in, const std::string& contactSheet) {
  std::ostringstream h;
  const Scene& scene = in.scene;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>shadowplay report: "
    << escapeXml(scene.name) << "</title>\n<style>" << kStyle << "</style>\n<script>" << kErrorCapture
    << "</script>\n</head><body>\n<h1>" << escapeXml(scene.name) << "</h1>\n<p>Scene <code>" << escapeXml(scene.file)
    << "</code>: " << scene.screen.width << "×" << scene.screen.height << " px, " << fixed(scene.screen.fps, 0)
    << " fps, " << in.frames.size() << " frames, " << scene.actors.size() << " actor(s).</p>\n<p id=\"errors\" data-count=\"0\"></p>\n";

  h << "<section><h2>Film</h2>\n";
  if (in.video)
    h << "<video id=\"film\" controls preload=\"metadata\" src=\"" << escapeXml(*in.video) << "\"></video>\n";
  else
    h << "<p class=\"note\">No video (the encode stage has not run, or wrote PNG frames only).</p>\n";
  h << "</section>\n<section><h2>Contact sheet</h2>\n";
  if (!contactSheet.empty())
    h << "<img class=\"sheet\" src=\"" << escapeXml(contactSheet) << "\" alt=\"contact sheet of the rendered frames\">\n";
  else
    h << "<p class=\"note\">No frames (the render stage has not run).</p>\n";
  h << "</section>\n";

  h << "<section><h2>Arm joints over time (cf. the paper's Figure 8)</h2>\n";
  bool anyMotion = false;
  for (const ActorMotion& motion : in.motions) {
    if (motion.frames.empty()) continue;
    anyMotion = true;
    if (in.motions.size() > 1) h << "<h3>" << escapeXml(motion.actor) << "</h3>\n";
    h << "<p>From <code>" << escapeXml(motion.source) << "</code> (" << escapeXml(motion.actor)
      << "); joint 5 bold, its swing limits dashed red; dotted lines: key frames.</p>\n"
      << jointPlotSvg(scene, motion, 5);
  }
  if (!anyMotion) h << "<p class=\"note\">No per-frame motion yet (secondary and legs stages have not run).</p>\n";
  if (in.sound && !in.sound->peaks.empty()) {
    double t0 = 0, t1 = in.sound->seconds;
    if (!in.motions.empty() && !in.motions.front().frames.empty())
      t0 = in.motions.front().frames.front().t, t1 = in.motions.front().frames.back().t;
    h << "<p>Soundtrack (<code>mix.wav</code>, " << in.sound->clips << " clip(s)), on the same time axis: peak "
      << fixed(in.sound->peakDbfs, 1) << " dBFS after the limiter (" << fixed(in.sound->peakBeforeLimiterDbfs, 1)
      << " dBFS before); shaded: captions.</p>\n"
      << waveformSvg(in.sound->peaks, in.sound->seconds, t0, t1, scene.captions);
  }
  h << "</section>\n";
  captionsSection(h, in);
  bool anyWalk = false;
  for (const ActorMotion& motion : in.motions) anyWalk = anyWalk || !motion.walk.empty();
  if (anyWalk) {
    // The walking figures of issue 13 against their targets, per actor.
    struct Row {
      const char* key;
      const char* what;
      double scale;
      const char* unit;
      const char* target;
      bool atMost;
      double limit;
    };
    const Row rows[] = {
        {"lower_foot_on_surface", "lower foot within 1 cm of the surface", 100, "% of frames", "&ge; 90", false, 90},
        {"lower_foot_clearance_p95", "lower foot's clearance, 95th percentile", 100, "cm", "&le; 1", true, 1},
        {"planted_slip_p95", "planted foot's travel per frame, 95th percentile", 1000, "mm", "&le; 4", true, 4},
        {"thigh_correlation", "correlation of j7 and j9 while moving", 1, "", "&le; &minus;0.3", true, -0.3},
        {"near_thigh_range", "near thigh's range while moving", 180 / M_PI, "deg", "&ge; 15", false, 15},
        {"leg_second_difference_p99", "leg joints' second difference, 99th percentile", 1, "rad/frame&sup2;", "&le; 0.08", true, 0.08},
        {"pelvis_step_ratio_p99", "pelvis |step &minus; previous| / median step, 99th percentile", 1, "", "&le; 0.5", true, 0.5}};
    h << "<section><h2>Walking</h2>\n<p>Measured on <code>motion.json</code> (issue 13's targets).</p>\n";
    for (const ActorMotion& motion : in.motions) {
      if (motion.walk.empty()) continue;
      if (in.motions.size() > 1) h << "<h3>" << escapeXml(motion.actor) << "</h3>\n";
      h << "<table><tr><th>figure</th><th>value</th><th>target</th><th>met</th></tr>\n";
      for (const Row& row : rows) {
        auto it = motion.walk.find(row.key);
        if (it == motion.walk.end()) continue;
        const double v = it->second * row.scale;
        const bool met = row.atMost ? v <= row.limit : v >= row.limit;
        char value[64];
        std::snprintf(value, sizeof value, "%.3g", v);
        h << "<tr><td>" << row.what << "</td><td>" << value << " " << row.unit << "</td><td>" << row.target
          << "</td><td>" << (met ? "yes" : "no") << "</td></tr>\n";
      }
      h << "</table>\n";
    }
    h << "</section>\n";
  }
  h << "<section><h2>Pelvis path</h2>\n<p>Each actor's pelvis track over the scene; circles: key frames.</p>\n"
    << pelvisPathSvg(scene, in.motions) << "</section>\n";

  plannerSection(h, in);
  stagesSection(h, in);
  h << "<script>" << kPageScript << "</script>\n</body></html>\n";
  return h.str();
}

}  // namespace sp
