// Reads and validates a scene file (docs/scene-format.md) and the puppets it names.
#pragma once

#include <string>

#include "pipeline/file_system.h"
#include "pipeline/scene_model.h"
#include "stages/parse/puppet_parser.h"

namespace sp {

// Parses a scene. Every error is a bad-input Status "file:line:col: error: ..." with the line
// and a caret. `deps` receives every file read (puppets, meshes, textures).
StatusOr<Scene> parseSceneFile(FileSystem& fs, const std::string& path, ParseDeps& deps);

}  // namespace sp
