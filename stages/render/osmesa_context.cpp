// The OSMesa backend: a core-profile context drawing into a small client buffer (the renderer
// draws into framebuffer objects, so the buffer only satisfies OSMesaMakeCurrent).
// glcorearb.h (through gl_context.h) must come before osmesa.h, which pulls in GL/gl.h.
#include "stages/render/gl_context.h"

#include <GL/osmesa.h>

#include <vector>

namespace sp {

namespace {

class OsMesaContext : public GlContext {
 public:
  OsMesaContext(OSMesaContext context, std::string description)
      : context_(context), description_(std::move(description)) {}
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

  std::string describe() const override { return description_; }

  OSMesaContext context_;
  std::vector<unsigned char> buffer_;
  std::string description_;

  // Fills the entry-point table once the context is current.
  Status loadApi() {
    return gl_.load([](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); });
  }
};

constexpr int kBufferSize = 16;  // px, side of the unused default framebuffer

}  // namespace

StatusOr<std::unique_ptr<GlContext>> makeOsMesaContext() {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext raw = OSMesaCreateContextAttribs(attributes, nullptr);
  if (raw == nullptr) return Status::failed("OSMesa: cannot create a 3.3 core-profile context");
  auto context = std::make_unique<OsMesaContext>(raw, "");
  context->buffer_.assign(kBufferSize * kBufferSize * 4, 0);
  if (!OSMesaMakeCurrent(raw, context->buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize))
    return Status::failed("OSMesa: cannot make the context current");
  SP_RETURN_IF_ERROR(context->loadApi());
  context->description_ = "osmesa: " + describeCurrentGl(context->gl());
  return std::unique_ptr<GlContext>(std::move(context));
}

}  // namespace sp
