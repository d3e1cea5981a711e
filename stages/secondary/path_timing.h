// Timing a path: poses spaced by the pelvis's arc length, at a walking pace (steady speed with
// short speed-up and slow-down ramps), with ease-in/ease-out at the key frames, or at linear
// progress, sampled at given times.
#pragma once

#include <string>
#include <vector>

#include "stages/secondary/pose_interpolation.h"

namespace sp {

// How progress along a phase follows time.
enum class Easing { kWalk, kEase, kLinear };

// Parses the scene's timing.easing ("walk" | "ease" | "linear").
StatusOr<Easing> easingFromName(const std::string& name);

// Share of the phase's path covered at a share u (0..1) of its duration: the quintic
// smootherstep for kEase (zero speed and acceleration at both key frames), u for kLinear. For
// kWalk, the walking pace of a phase of 1 s (see walkingPaceProgress).
double easedProgress(double u, Easing easing);

// The walking pace's speed-up (and slow-down) ramp, s, where the phase is long enough.
inline constexpr double kWalkRampSeconds = 0.5;
// The largest share of a phase that one ramp takes (a short phase ramps over this share).
inline constexpr double kWalkRampMaxShare = 0.25;

// Share of its duration (0..kWalkRampMaxShare) that each ramp of a walking-pace phase lasting
// `duration` s takes.
double walkRampShare(double duration);

// Share of the phase's path covered at a share u (0..1) of its duration at a walking pace whose
// ramps take `rampShare` (0 < rampShare <= 1/2) each: the speed rises from 0 to a steady pace
// along the quintic smootherstep (zero acceleration and jerk at both ends of a ramp), holds it,
// and falls back to 0 the same way at the end. The steady pace is 1 / (1 - rampShare) times
// the mean.
double walkingPaceProgress(double u, double rampShare);

// Share of the phase's path covered at a share u of a phase lasting `duration` s.
double phaseProgress(double u, Easing easing, double duration);

// The least pelvis travel between a phase's key frames, m, that kWalk times as a walk.
inline constexpr double kWalkMinTravel = 0.01;

// The easing of one phase under the scene's `easing`: kWalk keeps the walking pace for a phase
// the legs stage stands on the surface (`grounded`) whose pelvis travels at least kWalkMinTravel
// from key frame to key frame (`pelvisTravel`, m); it eases any other (a bow or a turn on the
// spot, a puppet held up by its rod) as kEase. kEase and kLinear hold for every phase.
Easing phaseEasing(Easing scene, bool grounded, double pelvisTravel);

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

// Measures along the path at `times` (each inside [t0, t1]): phaseProgress((t - t0) / (t1 - t0))
// of the length; exactly 0 at t0 and length() at t1.
std::vector<double> phaseMeasures(const ArcLengthPath& path, double t0, double t1, const std::vector<double>& times,
                                  Easing easing);

// Poses of one phase at `times` (each inside [t0, t1]): progress phaseProgress((t - t0) / (t1 - t0))
// of the path's measure. t == t0 gives the first vertex and t == t1 the last, exactly.
std::vector<Configuration> samplePhase(const ArcLengthPath& path, double t0, double t1,
                                       const std::vector<double>& times, Easing easing);

// Frame times from the first key frame time to the last, one per 1/fps (t0 + i / fps); a frame
// within 1e-9 s of a key frame time takes that time exactly, and the last key frame time is
// appended when it does not fall on a frame.
std::vector<double> frameTimes(const std::vector<double>& keyTimes, double fps);

}  // namespace sp
