#include "stages/render/gl_program.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace sp {

namespace {

StatusOr<GLuint> compileShader(const GlApi& gl, GLenum type, const std::string& source, const std::string& label) {
  GLuint shader = gl.CreateShader(type);
  const char* text = source.c_str();
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(std::max(length, 1)));
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteShader(shader);
    return Status::failed("render: shader " + label + (type == GL_VERTEX_SHADER ? ".vert" : ".frag") +
                          " does not compile: " + std::string(log.data()));
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(GlProgram&& other) noexcept { *this = std::move(other); }

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  if (this != &other) {
    if (gl_ && id_) gl_->DeleteProgram(id_);
    gl_ = other.gl_;
    id_ = other.id_;
    uniforms_ = std::move(other.uniforms_);
    other.id_ = 0;
  }
  return *this;
}

GlProgram::~GlProgram() {
  if (gl_ && id_) gl_->DeleteProgram(id_);
}

StatusOr<GlProgram> GlProgram::create(const GlApi& gl, const std::string& vertexSource,
                                      const std::string& fragmentSource, const std::string& label) {
  auto vertex = compileShader(gl, GL_VERTEX_SHADER, vertexSource, label);
  if (!vertex.isOk()) return vertex.status();
  auto fragment = compileShader(gl, GL_FRAGMENT_SHADER, fragmentSource, label);
  if (!fragment.isOk()) {
    gl.DeleteShader(*vertex);
    return fragment.status();
  }
  GlProgram program;
  program.gl_ = &gl;
  program.id_ = gl.CreateProgram();
  gl.AttachShader(program.id_, *vertex);
  gl.AttachShader(program.id_, *fragment);
  gl.LinkProgram(program.id_);
  gl.DeleteShader(*vertex);
  gl.DeleteShader(*fragment);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program.id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetProgramiv(program.id_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(std::max(length, 1)));
    gl.GetProgramInfoLog(program.id_, static_cast<GLsizei>(log.size()), nullptr, log.data());
    return Status::failed("render: shader program " + label + " does not link: " + std::string(log.data()));
  }
  return program;
}

GLint GlProgram::uniform(const char* name) {
  auto it = uniforms_.find(name);
  if (it != uniforms_.end()) return it->second;
  GLint location = gl_->GetUniformLocation(id_, name);
  uniforms_[name] = location;
  return location;
}

}  // namespace sp
