// The EGL backend: Mesa's surfaceless platform, a desktop-GL 3.3 core context with no surface;
// the renderer draws into framebuffer objects.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>

#include "stages/render/gl_context.h"

namespace sp {

namespace {

class EglContext : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    // The display is shared by every context of the process; it stays initialised.
  }

  std::string describe() const override { return description_; }

  EGLDisplay display_;
  EGLContext context_;
  std::string description_;

  Status loadApi() {
    return gl_.load([](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); });
  }
};

std::string eglErrorText(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", eglGetError());
  return "EGL: " + what + " (error " + code + ")";
}

}  // namespace

StatusOr<std::unique_ptr<GlContext>> makeEglContext() {
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (clientExtensions == nullptr ||
      std::string(clientExtensions).find("EGL_MESA_platform_surfaceless") == std::string::npos)
    return Status::failed("EGL: the surfaceless platform (EGL_MESA_platform_surfaceless) is not available");
  EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) return Status::failed(eglErrorText("no surfaceless display"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return Status::failed(eglErrorText("cannot initialise the display"));
  if (!eglBindAPI(EGL_OPENGL_API)) return Status::failed(eglErrorText("desktop OpenGL is not supported"));

  const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count == 0)
    return Status::failed(eglErrorText("no desktop-GL config"));
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
  EGLContext raw = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (raw == EGL_NO_CONTEXT) return Status::failed(eglErrorText("cannot create a 3.3 core-profile context"));
  auto context = std::make_unique<EglContext>(display, raw);
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, raw))
    return Status::failed(eglErrorText("cannot make the context current without a surface"));
  SP_RETURN_IF_ERROR(context->loadApi());
  context->description_ = "egl: " + describeCurrentGl(context->gl());
  return std::unique_ptr<GlContext>(std::move(context));
}

}  // namespace sp
