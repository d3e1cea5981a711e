// The walking figures of issue 13, measured on final frames (motion.json's): how close the
// lower foot is to the surface, how much a planted foot slips, whether the legs step in
// opposition, how smooth the legs and the pelvis are. A check anyone can redo on the file.
#pragma once

#include <string>
#include <vector>

#include "pipeline/scene_model.h"
#include "stages/legs/leg_search.h"
#include "motion/timed_path.h"

namespace sp {

struct WalkMetrics {
  long frames = 0;
  long movingFrames = 0;             // frames whose pelvis moves faster than 5 cm/s
  double lowerFootOnSurface = 0;     // fraction of frames with the lower foot within 1 cm of the surface
  double lowerFootClearanceP95 = 0;  // m, 95th percentile of the lower foot's height above the surface
  double plantedSlipP95 = 0;         // m per frame, 95th percentile of a planted foot's travel (see measureWalk)
  double nearSurfaceSlipP95 = 0;     // m per frame, the same over every foot within 1 cm in two frames (swings skimming in or out included)
  double thighCorrelation = 0;       // correlation of j7 and j9 over the moving frames
  double nearThighRange = 0;         // rad, max - min of j7 over the moving frames
  double legSecondDifferenceP99 = 0; // rad/frame^2, 99th percentile over joints 7-10
  double pelvisStepRatioP99 = 0;     // |step - previous step| / median step, 99th percentile
};

// Measures `frames` of `puppet` among `obstacles` (the actor's same-layer objects), each frame
// facing as `facings` says (1 or -1; empty: all 1). A foot carried by a turn (the flip) is not
// counted as slipping. A foot is planted from one frame to the next when `plantedFeet` (per
// frame, bit 0 the first leg's foot, bit 1 the second's: the contact model's stance feet, as
// motion.json's stats.planted_feet records them) says so at both; without it, when it is within
// 1 cm of the surface in three consecutive frames (the pair and the frame before or after), so
// that a swinging foot skimming the surface for a frame as it lifts or lands is not taken for a
// planted one. Its travel is that of its lowest vertex at the first frame.
WalkMetrics measureWalk(const Puppet& puppet, const NamedPolygons& obstacles,
                        const std::vector<TimedConfiguration>& frames, const std::vector<int>& facings = {},
                        const std::vector<int>& plantedFeet = {});

// One line of the figures, for build.log and the report.
std::string walkMetricsLine(const WalkMetrics& m);

}  // namespace sp
