// GlProgram: a linked vertex + fragment shader pair with cached uniform locations.
#pragma once

#include <map>
#include <string>

#include "pipeline/status.h"
#include "stages/render/gl_api.h"

namespace sp {

class GlProgram {
 public:
  GlProgram() = default;
  GlProgram(GlProgram&& other) noexcept;
  GlProgram& operator=(GlProgram&& other) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  ~GlProgram();

  // Compiles and links; the error names `label` and carries the driver's log.
  static StatusOr<GlProgram> create(const GlApi& gl, const std::string& vertexSource,
                                    const std::string& fragmentSource, const std::string& label);
  GLuint id() const { return id_; }
  // Location of a uniform (-1 when the driver optimised it away; GL ignores -1).
  GLint uniform(const char* name);

 private:
  const GlApi* gl_ = nullptr;
  GLuint id_ = 0;
  std::map<std::string, GLint> uniforms_;
};

}  // namespace sp
