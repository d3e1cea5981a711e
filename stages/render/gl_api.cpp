#include "stages/render/gl_api.h"

#include <cstdio>

namespace sp {

Status GlApi::load(const std::function<void*(const char*)>& procAddress) {
#define SP_GL_LOAD(type, name)                                              \
  name = reinterpret_cast<type>(procAddress("gl" #name));                   \
  if (name == nullptr) return Status::failed("GL function gl" #name " is not available");
  SP_GL_FUNCTIONS(SP_GL_LOAD)
#undef SP_GL_LOAD
  return Status::ok();
}

std::string GlApi::errorText(const std::string& where) const {
  GLenum error = GetError();
  if (error == GL_NO_ERROR) return "";
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  return where + ": GL error " + code;
}

}  // namespace sp
