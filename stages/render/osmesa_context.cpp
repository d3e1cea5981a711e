// The OSMesa backend: a core-profile context drawing into a small client buffer (the renderer
// draws into framebuffer objects, so the buffer only satisfies OSMesaMakeCurrent).
// glcorearb.h (through gl_context.h) must come before osmesa.h, which pulls in GL/gl.h.
#include "stages/render/gl_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <type_traits>
#include <vector>

namespace sp {

namespace {

constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

// OSMesa's entry points. The library is loaded when the first context is made, not linked:
// it links LLVM, whose loading took 0.08 s of every process's start, rendering or not.
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
};

// The entry points, loaded once; an error names the library and why it did not load.
StatusOr<const OsMesaApi*> osMesaApi() {
  static const StatusOr<const OsMesaApi*> loaded = []() -> StatusOr<const OsMesaApi*> {
    // Global, as when it was linked: its GL entry points are then the process's.
    void* library = dlopen(kOsMesaLibrary, RTLD_NOW | RTLD_GLOBAL);
    if (library == nullptr)
      return Status::failed(std::string("OSMesa: cannot load ") + kOsMesaLibrary + " (Debian: libosmesa6): " + dlerror());
    auto* api = new OsMesaApi;  // kept for the process, as the library is
    bool found = true;
    auto load = [&](auto& entry, const char* name) {
      entry = reinterpret_cast<std::remove_reference_t<decltype(entry)>>(dlsym(library, name));
      found = found && entry != nullptr;
    };
    load(api->createContextAttribs, "OSMesaCreateContextAttribs");
    load(api->makeCurrent, "OSMesaMakeCurrent");
    load(api->destroyContext, "OSMesaDestroyContext");
    load(api->getProcAddress, "OSMesaGetProcAddress");
    if (!found) return Status::failed(std::string("OSMesa: ") + kOsMesaLibrary + " lacks an OSMesa entry point");
    return static_cast<const OsMesaApi*>(api);
  }();
  return loaded;
}

class OsMesaContext : public GlContext {
 public:
  OsMesaContext(const OsMesaApi& api, OSMesaContext context, std::string description)
      : api_(api), context_(context), description_(std::move(description)) {}
  ~OsMesaContext() override { api_.destroyContext(context_); }

  std::string describe() const override { return description_; }

  const OsMesaApi& api_;
  OSMesaContext context_;
  std::vector<unsigned char> buffer_;
  std::string description_;

  // Fills the entry-point table once the context is current.
  Status loadApi() {
    auto getProcAddress = api_.getProcAddress;
    return gl_.load([getProcAddress](const char* name) { return reinterpret_cast<void*>(getProcAddress(name)); });
  }
};

constexpr int kBufferSize = 16;  // px, side of the unused default framebuffer

}  // namespace

StatusOr<std::unique_ptr<GlContext>> makeOsMesaContext() {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  auto api = osMesaApi();
  if (!api.isOk()) return api.status();
  OSMesaContext raw = (*api)->createContextAttribs(attributes, nullptr);
  if (raw == nullptr) return Status::failed("OSMesa: cannot create a 3.3 core-profile context");
  auto context = std::make_unique<OsMesaContext>(**api, raw, "");
  context->buffer_.assign(kBufferSize * kBufferSize * 4, 0);
  if (!(*api)->makeCurrent(raw, context->buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize))
    return Status::failed("OSMesa: cannot make the context current");
  SP_RETURN_IF_ERROR(context->loadApi());
  context->description_ = "osmesa: " + describeCurrentGl(context->gl());
  return std::unique_ptr<GlContext>(std::move(context));
}

}  // namespace sp
