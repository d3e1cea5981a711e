// Helpers for the report tests: a small scene and stage records in a FakeFileSystem.
#pragma once

#include <string>

#include "pipeline/file_system.h"
#include "pipeline/scene_model.h"

namespace sp::testing {

// A 3.2 x 1.8 m scene, one actor with key frames at t = 0 (x 0.4) and t = 2 (x 2.4), arm
// groups on joints 3-4 and 5-6, one ground object.
Scene smallScene();

// A minimal stamp of `stage` with the given outputs and run time.
std::string stampJson(const std::string& stage, const std::vector<std::string>& outputs, double seconds);

// motion.json text: `frames` frames at 10 fps, joint 5 at 0.1 * frame index rad, pelvis x = 0.4 + 0.1 i.
std::string motionJson(int frames);

// PNG bytes of a w x h frame filled with one colour (BGR).
std::string solidPng(int w, int h, int b, int g, int r);

}  // namespace sp::testing
