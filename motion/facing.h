// Which way an actor faces (issue 13): 1 towards +x, -1 towards -x. A puppet facing -1 is its
// mirror image about the vertical through its pelvis (Kinematics::jointFrames(q, facing)); its
// configuration keeps the puppet's own angles. It turns at key frames only.
#pragma once

#include <string>
#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

inline constexpr int kFacingRight = 1;
inline constexpr int kFacingLeft = -1;

// The facing from each key frame until the next: the key frame's own `facing`, else the
// actor's. `auto` faces the way the pelvis travels to the next key frame (when x changes by
// more than 1 mm) and keeps the facing before it where x does not change (a pause, a climb);
// key frames before the first travel face that travel (right when nothing travels). The last
// key frame keeps the facing before it unless it names one.
std::vector<int> keyFrameFacings(const Actor& actor);

// The facing at time t: the facing of the last key frame at or before t (the first's before it).
int facingAtTime(const Actor& actor, const std::vector<int>& keyFacings, double t);

// True when any key frame faces left (a left-facing collision world is needed).
bool anyFacingLeft(const std::vector<int>& keyFacings);

// "left" or "right", for messages.
std::string facingName(int facing);

}  // namespace sp
