// The GLSL files of the renderer: where they are and their text (part of the render stage's key).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pipeline/file_system.h"
#include "pipeline/status.h"

namespace sp {

// The shader files the renderer loads, by name, from the shader folder.
const std::vector<std::string>& shaderFileNames();
// The folder holding the GLSL files: $SHADOWPLAY_SHADERS, else ./shaders, else the source tree's.
std::string shaderDirectory(FileSystem& fs);
// Reads every shader file (name -> text).
StatusOr<std::map<std::string, std::string>> loadShaderSources(FileSystem& fs, const std::string& dir);

}  // namespace sp
