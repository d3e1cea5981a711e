// Where the renderer's poses come from: the legs stage's final motion, or (for previews and
// tests) the key frames interpolated linearly in time at the scene's frame rate.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "formats/motion_file.h"
#include "motion/timed_path.h"
#include "pipeline/scene_model.h"

namespace sp {

// One film frame: its time and a configuration per actor (in Scene::actors order).
struct FramePoses {
  double time = 0;                    // s
  std::vector<Configuration> actors;  // q of each actor
  std::vector<int> facings;           // each actor's facing: 1, or -1 mirrored (empty: all 1)
  std::vector<std::vector<double>> dangling;  // each actor's dangling-part angles, puppet order (empty: rest)
};

// Every frame of the film, t = i / fps for i = 0 .. floor(lastKeyTime * fps). Entries a key
// frame leaves free take the previous key frame's value (the rest angle before the first).
std::vector<FramePoses> poseSource(const Scene& scene);

// The frames of the final motion: one per frame of the longest actor motion (the film's time
// line, t = i / fps and the last key frame's time), each actor at its motion's pose then
// (held at its first and last frame outside its own time span), facing as its motion says, its
// dangling parts at the angles of the nearer motion frame (their rest angles where none). An
// actor missing from `motion` follows its key frames, facing as they resolve (motion/facing.h).
std::vector<FramePoses> posesFromMotion(const Scene& scene, const MotionFile& motion);

}  // namespace sp
