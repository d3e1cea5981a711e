// Helpers for the primary tests: a scene written to a temp folder, and the shipped scenes.
#pragma once

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "../test_support.h"
#include "pipeline/file_system.h"
#include "stages/parse/scene_parser.h"

namespace sp::testing {

// A small scene: ground on the stage layer, an optional closed box (four walls) around
// `box` = (x0, y0, x1, y1), a tree on another layer, and the given key frames (YAML lines).
inline std::string writeScene(const std::string& dir, const std::string& name, const std::string& keyframes,
                              const std::string& planner = "{seed: 5, step: 0.05, iterations: 20000, restarts: 2}",
                              bool closedBox = false) {
  std::string path = dir + "/" + name + ".yaml";
  std::ofstream f(path);
  f << "screen: {size: [3.2, 1.8], resolution: [320, 180], fps: 25}\n"
       "lantern: {position: [1.6, 1.2], distance: 1.0, size: 0.1, colour: [1, 0.8, 0.5], flicker: 0.0}\n"
       "layers:\n  - {name: trees, depth: 0.2}\n  - {name: stage, depth: 0.0}\n"
       "objects:\n"
       "  - {name: ground, layer: stage, polygon: [[0, 0], [3.2, 0], [3.2, 0.2], [0, 0.2]]}\n"
       "  - {name: tree, layer: trees, polygon: [[1.2, 0.2], [1.4, 0.2], [1.4, 1.5], [1.2, 1.5]]}\n";
  if (closedBox)
    f << "  - {name: box_left, layer: stage, polygon: [[2.2, 0.2], [2.25, 0.2], [2.25, 1.6], [2.2, 1.6]]}\n"
         "  - {name: box_right, layer: stage, polygon: [[3.1, 0.2], [3.15, 0.2], [3.15, 1.6], [3.1, 1.6]]}\n"
         "  - {name: box_lid, layer: stage, polygon: [[2.2, 1.6], [3.15, 1.6], [3.15, 1.65], [2.2, 1.65]]}\n";
  f << "actors:\n  - name: scholar\n    puppet: " << sourceDir() << "/puppets/scholar/puppet.yaml\n"
    << "    layer: stage\n    keyframes:\n"
    << keyframes << "pattern:\n  stride: 0.7\n  groups:\n"
    << "    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}\n"
    << "    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}\n"
    << "planner: " << planner << "\n";
  return path;
}

}  // namespace sp::testing
