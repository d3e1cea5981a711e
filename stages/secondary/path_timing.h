// Timing a path: poses spaced by the pelvis's arc length, with ease-in/ease-out at the key frames
// (or linear progress), sampled at given times.
#pragma once

#include <string>
#include <vector>

#include "stages/secondary/pose_interpolation.h"

namespace sp {

// How progress along a phase follows time.
enum class Easing { kEase, kLinear };

// Parses the scene's timing.easing ("ease" | "linear").
StatusOr<Easing> easingFromName(const std::string& name);

// Share of the phase's path covered at a share u (0..1) of its duration: the quintic
// smootherstep for kEase (zero speed and acceleration at both key frames), u for kLinear.
double easedProgress(double u, Easing easing);

// A piecewise-linear path parametrised by pelvis arc length. A segment's measure is its pelvis
// travel plus kTurnMetresPerRadian times its angular change, so turning on the spot takes time too.
class ArcLengthPath {
 public:
  static constexpr double kTurnMetresPerRadian = 0.01;

  ArcLengthPath(std::vector<Configuration> vertices, const PoseInterpolator& interpolator);

  // Total measure, m.
  double length() const { return cumulative_.back(); }
  // Pose at measure s (clamped to the ends; the ends give the first and last vertex exactly).
  Configuration at(double s) const;
  const std::vector<Configuration>& vertices() const { return vertices_; }
  // Measure at each vertex (0 at the first, length() at the last).
  const std::vector<double>& vertexMeasures() const { return cumulative_; }

 private:
  std::vector<Configuration> vertices_;
  std::vector<double> cumulative_;
  const PoseInterpolator& interpolator_;
};

// Measures along the path at `times` (each inside [t0, t1]): easedProgress((t - t0) / (t1 - t0))
// of the length; exactly 0 at t0 and length() at t1.
std::vector<double> phaseMeasures(const ArcLengthPath& path, double t0, double t1, const std::vector<double>& times,
                                  Easing easing);

// Poses of one phase at `times` (each inside [t0, t1]): progress easedProgress((t - t0) / (t1 - t0))
// of the path's measure. t == t0 gives the first vertex and t == t1 the last, exactly.
std::vector<Configuration> samplePhase(const ArcLengthPath& path, double t0, double t1,
                                       const std::vector<double>& times, Easing easing);

// Frame times from the first key frame time to the last, one per 1/fps (t0 + i / fps); a frame
// within 1e-9 s of a key frame time takes that time exactly, and the last key frame time is
// appended when it does not fall on a frame.
std::vector<double> frameTimes(const std::vector<double>& keyTimes, double fps);

}  // namespace sp
