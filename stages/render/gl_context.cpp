#include "stages/render/gl_context.h"

namespace sp {

StatusOr<std::unique_ptr<GlContext>> makeGlContext(const std::string& backend) {
  if (backend == "osmesa") return makeOsMesaContext();
  if (backend == "egl") return makeEglContext();
  return Status::usage("unknown GL backend '" + backend + "' (use osmesa or egl)");
}

std::string describeCurrentGl(const GlApi& gl) {
  auto text = [&](GLenum name) {
    const GLubyte* s = gl.GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_RENDERER) + ", " + text(GL_VERSION);
}

}  // namespace sp
