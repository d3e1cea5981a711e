#include "stages/render/shader_sources.h"

#include <cstdlib>

namespace sp {

const std::vector<std::string>& shaderFileNames() {
  static const std::vector<std::string> names{"layer.vert", "layer.frag",     "fullscreen.vert", "blur.frag",
                                              "composite.frag", "light.frag", "rod.vert", "rod.frag"};
  return names;
}

std::string shaderDirectory(FileSystem& fs) {
  if (const char* env = std::getenv("SHADOWPLAY_SHADERS")) return env;
  if (fs.exists("shaders/layer.frag")) return "shaders";
#ifdef SP_RENDER_SHADER_DIR
  return SP_RENDER_SHADER_DIR;
#else
  return "shaders";
#endif
}

StatusOr<std::map<std::string, std::string>> loadShaderSources(FileSystem& fs, const std::string& dir) {
  std::map<std::string, std::string> sources;
  for (const std::string& name : shaderFileNames()) {
    auto text = fs.readFile(joinPath(dir, name));
    if (!text.isOk()) return Status::ioError("render: cannot read shader " + joinPath(dir, name));
    sources[name] = *text;
  }
  return sources;
}

}  // namespace sp
