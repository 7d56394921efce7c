// OSMesa backend, loaded with dlopen at run time so the binary never links LLVM/OSMesa and still
// starts on machines without it. Renders into FBOs; the OSMesa buffer itself is a tiny dummy.
#include "platform/gl_context.h"

#include <dlfcn.h>

#include <vector>

namespace terranaut::platform {
namespace {

using OSMesaContextHandle = void*;
using CreateAttribsFn = OSMesaContextHandle (*)(const int*, OSMesaContextHandle);
using MakeCurrentFn = unsigned char (*)(OSMesaContextHandle, void*, unsigned, int, int);
using DestroyFn = void (*)(OSMesaContextHandle);
using GetProcFn = void* (*)(const char*);

// Values from GL/osmesa.h (kept here so the build does not need the header).
constexpr int kFormat = 0x22, kRgba = 0x1908, kDepthBits = 0x30, kStencilBits = 0x31, kProfile = 0x33,
              kCoreProfile = 0x34, kMajor = 0x36, kMinor = 0x37;
constexpr unsigned kUnsignedByte = 0x1401;

GetProcFn g_getProc = nullptr;
void* getProc(const char* name) {
  return g_getProc(name);
}

class OSMesaContext final : public GlContext {
public:
  OSMesaContext(void* lib, OSMesaContextHandle ctx, DestroyFn destroy, glm::ivec2 size)
      : lib_(lib), ctx_(ctx), destroy_(destroy), size_(size) {}
  ~OSMesaContext() override {
    destroy_(ctx_);
    // The library stays loaded: Mesa registers atexit handlers that must outlive dlclose.
    (void)lib_;
  }
  Backend backend() const override { return Backend::OSMesa; }
  std::string detail() const override { return "libOSMesa (dlopen)"; }
  glm::ivec2 framebufferSize() const override { return size_; }
  std::vector<unsigned char> dummy = std::vector<unsigned char>(16 * 16 * 4);

private:
  void* lib_;
  OSMesaContextHandle ctx_;
  DestroyFn destroy_;
  glm::ivec2 size_;
};

} // namespace

namespace detail {
std::unique_ptr<GlContext> createOSMesaContext(const ContextRequest& req, std::string& why) {
  void* lib = nullptr;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
    if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL)))
      break;
  }
  if (!lib) {
    why = std::string("libOSMesa.so.8 not found (") + dlerror() + "); install libosmesa6";
    return nullptr;
  }
  auto create = reinterpret_cast<CreateAttribsFn>(dlsym(lib, "OSMesaCreateContextAttribs"));
  auto makeCurrent = reinterpret_cast<MakeCurrentFn>(dlsym(lib, "OSMesaMakeCurrent"));
  auto destroy = reinterpret_cast<DestroyFn>(dlsym(lib, "OSMesaDestroyContext"));
  g_getProc = reinterpret_cast<GetProcFn>(dlsym(lib, "OSMesaGetProcAddress"));
  if (!create || !makeCurrent || !destroy || !g_getProc) {
    why = "libOSMesa lacks OSMesaCreateContextAttribs (needs Mesa >= 11.2)";
    return nullptr;
  }
  OSMesaContextHandle ctx = nullptr;
  for (int minor : {6, 5}) {
    const int attrs[] = {kFormat,      kRgba,  kDepthBits, 24,     kStencilBits, 8, kProfile,
                         kCoreProfile, kMajor, 4,          kMinor, minor,        0};
    if ((ctx = create(attrs, nullptr)))
      break;
  }
  if (!ctx) {
    why = "OSMesaCreateContextAttribs gave no GL 4.6 or 4.5 core context";
    return nullptr;
  }
  auto c = std::make_unique<OSMesaContext>(lib, ctx, destroy, req.size);
  if (!makeCurrent(ctx, c->dummy.data(), kUnsignedByte, 16, 16)) {
    why = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  std::string glWhy;
  if (!loadGl(getProc, c->major, c->minor, glWhy)) {
    why = glWhy;
    return nullptr;
  }
  return c;
}
} // namespace detail

} // namespace terranaut::platform
