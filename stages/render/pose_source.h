// Where the renderer's poses come from. For now: the key frames, interpolated linearly in time
// at the scene's frame rate. Later this reads the legs stage's motion.json instead.
#pragma once

#include <vector>

#include "pipeline/scene_model.h"

namespace sp {

// One film frame: its time and a configuration per actor (in Scene::actors order).
struct FramePoses {
  double time = 0;                    // s
  std::vector<Configuration> actors;  // q of each actor
};

// Every frame of the film, t = i / fps for i = 0 .. floor(lastKeyTime * fps). Entries a key
// frame leaves free take the previous key frame's value (the rest angle before the first).
std::vector<FramePoses> poseSource(const Scene& scene);

}  // namespace sp
