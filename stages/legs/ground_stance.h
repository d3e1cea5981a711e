// Ground stance (issue 13): the pelvis height of an actor whose feet can reach a same-layer
// surface follows that surface, so that the supporting foot rests on it; on a slope the pelvis
// turns with it by a share of its angle, the torso back by as much. Key frames keep their t, x
// and the joints they name. A pose held clearly higher than its feet reach (a climb, a leap)
// stays as the planner wrote it, and the body above the legs stays collision-free.
#pragma once

#include <vector>

#include "pipeline/scene_model.h"
#include "stages/legs/leg_search.h"
#include "motion/timed_path.h"

namespace sp {

struct GroundStanceSettings {
  double reachMargin = 0.12;  // m: feet hanging up to this above the surface are grounded
  double reachBand = 0.06;    // m: over this much more the grounding fades out (above: free)
  double footSpan = 0.12;     // m: the surface is averaged over the pelvis x +- this (where the feet land)
  double lowSlack = 0.005;    // m: ... but taken no higher than this over the lowest point there
  double keyBlend = 0.6;      // s: a key frame's own leg pose sets the height this long around it
  double smoothTime = 0.16;   // s: the radius of the smoothing of the grounding
  double slopeTilt = 0.5;     // the share of the slope's angle (under the stride) the pelvis turns by
  double riserRiseFrom = -0.08;  // m along the walk from a high riser's edge: there the pelvis starts rising onto the tread
  double riserRiseTo = 0.04;     // m: ... and there it has risen by the riser's height (liftOverHighRisers)
};

struct GroundStanceStats {
  long framesGrounded = 0;     // frames lowered or raised onto the surface (fully or partly)
  long framesHeldByBody = 0;   // frames where the body above the legs kept the pelvis off the surface
  long framesTilted = 0;       // frames whose pelvis turned with the slope (by 0.5 deg or more)
};

// The height of the pelvis above the surface at which a leg leaning by `lean` (rad; 0: straight
// down) stands on it: from the hip to the middle of the sole (the legs have no ankle; the sole
// rocks from heel to toe).
double walkingPelvisHeight(const Puppet& puppet, double lean = 0);

// The room beyond a leg's folded reach (foldReach) that a high riser leaves it: a riser is high
// where a leg on its tread, under a hip at the stance height over the lower surface, comes
// nearer the hip than this much more than its folded reach, and a step up one lands this much
// farther from the hip than that reach.
inline constexpr double kRiserFoldSpare = 0.01;  // m

// Whether a riser `height` high (m) is high for this puppet's legs: a leg on its tread, under
// a hip at the stance height over the lower surface, would come within 1 cm of its folded reach
// (foldReach). The terrain's 11 cm step is, a stair's 5 cm riser is not (for the scholar).
bool isHighRiser(const Puppet& puppet, double height);

// 0 -> 1 over u in [0, 1] with no slope at either end (3 u^2 - 2 u^3), clamped outside.
double smoothStep01(double u);

// A copy of the puppet with outlines only above the legs (the body the grounding keeps free).
Puppet bodyOnlyPuppet(const Puppet& puppet);

// The pelvis height of ground stance: that of a leg at its hold reach (holdReach: the knee bent
// by kHoldBend, less the margin) leaning at the friction cone's edge, atan(contact.friction).
// Then a planted foot can hold from that lean ahead of the hip to that lean behind it with the
// hip at one height (the knee bends more between), and a step is as long as the friction lets a
// foot hold (a straight leg at that lean would leave the planted leg no reach to spare).
double stancePelvisHeight(const Puppet& puppet);

// The trajectory with the pelvis height grounded and, on a slope, the pelvis turned with it
// (θ and j2 change, not where a key frame names them). `keys` are the actor's key frames (their leg
// angles set the stance height at their times; from one whose `stance` is "free" to the next
// the pelvis keeps the planner's height, eased in and out over the smoothing radius outside).
std::vector<TimedConfiguration> groundTrajectory(const Puppet& puppet, const NamedPolygons& obstacles,
                                                 const std::vector<TimedConfiguration>& frames,
                                                 const std::vector<KeyFrame>& keys,
                                                 const GroundStanceSettings& settings, GroundStanceStats* stats);

// At a turn the puppet flips about the vertical through its pelvis, and each facing's frames are
// grounded apart in that facing's own frame (x' continuous across the flip): on a slope the
// pelvis turns with the surface the other way after the flip (uphill becomes downhill), so the
// grounding's offsets from the planner's pose (y, θ and the torso's j2) jump there, and every
// planted leg with them. Each jump is eased out over `blend` seconds either side of the flip
// (half of it taken up before, half after, smoothstep), so that the own-frame pose is
// continuous; the pelvis comes upright as it flips. A key frame naming θ or j2 keeps it; a frame
// whose body above the legs would touch takes the most of the easing that keeps it free
// (bisected). `planned[i]` is frame i before grounding, `grounded[i]` after it (both in the own
// frame); `segmentOf[i]` the facing segment of frame i and `obstacles[s]` that segment's
// obstacles (in its own frame). Returns the frames changed.
long easeStanceAcrossTurns(const Puppet& puppet, const std::vector<NamedPolygons>& obstacles,
                           const std::vector<size_t>& segmentOf, const std::vector<TimedConfiguration>& planned,
                           const std::vector<KeyFrame>& keys, double blend, std::vector<TimedConfiguration>& grounded);

}  // namespace sp
