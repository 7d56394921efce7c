// EGL backend: the device platform first (each device in turn: NVIDIA or Mesa), then Mesa's
// surfaceless platform. No surface is ever created; the renderer draws into FBOs only.
#include "platform/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vector>

namespace terranaut::platform {
namespace {

class EglContext final : public GlContext {
public:
  EglContext(EGLDisplay d, EGLContext c, glm::ivec2 size, std::string detail)
      : dpy_(d), ctx_(c), size_(size), detail_(std::move(detail)) {}
  ~EglContext() override {
    eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy_, ctx_);
    eglTerminate(dpy_);
  }
  Backend backend() const override { return Backend::Egl; }
  std::string detail() const override { return detail_; }
  glm::ivec2 framebufferSize() const override { return size_; }

private:
  EGLDisplay dpy_;
  EGLContext ctx_;
  glm::ivec2 size_;
  std::string detail_;
};

// Tries 4.6 then 4.5 core on an initialised display; returns the context or EGL_NO_CONTEXT.
EGLContext makeCoreContext(EGLDisplay dpy, bool debug, std::string& why) {
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why += "eglBindAPI(EGL_OPENGL_API) failed; ";
    return EGL_NO_CONTEXT;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  const EGLint cfgAttrs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLint n = 0;
  if (eglChooseConfig(dpy, cfgAttrs, &config, 1, &n) != EGL_TRUE || n == 0)
    config = EGL_NO_CONFIG_KHR;
  for (int minor : {6, 5}) {
    const EGLint attrs[] = {EGL_CONTEXT_MAJOR_VERSION,
                            4,
                            EGL_CONTEXT_MINOR_VERSION,
                            minor,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_CONTEXT_OPENGL_DEBUG,
                            debug ? EGL_TRUE : EGL_FALSE,
                            EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, attrs);
    if (ctx != EGL_NO_CONTEXT)
      return ctx;
  }
  why += "no GL 4.6 or 4.5 core context (eglCreateContext error 0x" + std::to_string(eglGetError()) + "); ";
  return EGL_NO_CONTEXT;
}

std::unique_ptr<GlContext> tryDisplay(EGLDisplay dpy, const ContextRequest& req, const std::string& what,
                                      std::string& why) {
  if (dpy == EGL_NO_DISPLAY) {
    why += what + ": no display; ";
    return nullptr;
  }
  EGLint maj = 0, min = 0;
  if (!eglInitialize(dpy, &maj, &min)) {
    why += what + ": eglInitialize failed; ";
    return nullptr;
  }
  EGLContext ctx = makeCoreContext(dpy, req.debug, why);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    if (ctx != EGL_NO_CONTEXT)
      eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    why += what + ": could not make a core context current; ";
    return nullptr;
  }
  auto c = std::make_unique<EglContext>(dpy, ctx, req.size, what);
  std::string glWhy;
  if (!detail::loadGl(reinterpret_cast<void* (*)(const char*)>(eglGetProcAddress), c->major, c->minor,
                      glWhy)) {
    why += what + ": " + glWhy + "; ";
    return nullptr;
  }
  return c;
}

} // namespace

namespace detail {
std::unique_ptr<GlContext> createEglContext(const ContextRequest& req, std::string& why) {
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!getPlatformDisplay) {
    why = "EGL_EXT_platform_base missing (no eglGetPlatformDisplayEXT)";
    return nullptr;
  }
  if (queryDevices) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (queryDevices(16, devices, &count) && count > 0) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (auto c = tryDisplay(dpy, req, "device platform #" + std::to_string(i), why))
          return c;
      }
    } else {
      why += "eglQueryDevicesEXT found no device; ";
    }
  } else {
    why += "EGL_EXT_device_enumeration missing; ";
  }
  EGLDisplay dpy = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (auto c = tryDisplay(dpy, req, "surfaceless platform", why))
    return c;
  return nullptr;
}
} // namespace detail

} // namespace terranaut::platform
