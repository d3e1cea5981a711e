// Inline SVG drawings for the report: the arm joints over time (the paper's Figure 8) and the
// pelvis path over the scene with the key frames marked.
#pragma once

#include <string>

#include "pipeline/scene_model.h"
#include "stages/report/report_inputs.h"

namespace sp {

// The joints the report plots: every joint of the scene's swing groups, in group order.
std::vector<int> armJoints(const Scene& scene);
// The same for one swing pattern (an actor's own).
std::vector<int> armJoints(const MotionPattern& pattern);

// A line chart of the arm joints' angles (degrees) over time of the actor `motion` is of (its
// swing pattern's joints); `highlight` is drawn thick, with its swing limits dashed, and the
// actor's key frame times as vertical lines.
std::string jointPlotSvg(const Scene& scene, const ActorMotion& motion, int highlight = 5);

// The screen with its objects (world space, y up), the pelvis track of each of `motions` (a
// colour per actor) and every actor's key frames as numbered circles.
std::string pelvisPathSvg(const Scene& scene, const std::vector<ActorMotion>& motions);

// The soundtrack's waveform (`peaks` over `seconds`) on the same time axis as jointPlotSvg for a
// motion from t0 to t1 (same width and margins, so it lines up under the arm plot), with the
// captions as shaded spans.
std::string waveformSvg(const std::vector<double>& peaks, double seconds, double t0, double t1,
                        const std::vector<Caption>& captions);

// Escapes text for HTML and SVG (&, <, >, ", ').
std::string escapeXml(const std::string& text);

}  // namespace sp
