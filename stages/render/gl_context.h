// GlContext: an off-screen OpenGL 3.3+ core context behind one small interface, with two
// backends: OSMesa (default) and EGL surfaceless. A context belongs to the thread that made it.
#pragma once

#include <memory>
#include <string>

#include "pipeline/status.h"
#include "stages/render/gl_api.h"

namespace sp {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // The entry points of this context (valid while it is current on this thread).
  const GlApi& gl() const { return gl_; }
  // Backend and renderer, e.g. "osmesa: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 core".
  virtual std::string describe() const = 0;

 protected:
  GlApi gl_;
};

// Creates a context for `backend` ("osmesa" or "egl") and makes it current on this thread.
// Rendering goes to framebuffer objects; the context's own surface is tiny or absent.
StatusOr<std::unique_ptr<GlContext>> makeGlContext(const std::string& backend);

// Backend constructors (gl_context.cpp dispatches to them).
StatusOr<std::unique_ptr<GlContext>> makeOsMesaContext();
StatusOr<std::unique_ptr<GlContext>> makeEglContext();

// Text of GL_RENDERER and GL_VERSION of the current context.
std::string describeCurrentGl(const GlApi& gl);

}  // namespace sp
