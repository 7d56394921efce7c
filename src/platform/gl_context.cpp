// Backend selection and the GL version gate shared by every backend.
#include "platform/gl_context.h"

#include "gl/gl.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace terranaut::platform {

const char* backendName(Backend b) {
  switch (b) {
  case Backend::Auto:
    return "auto";
  case Backend::Glfw:
    return "glfw";
  case Backend::Egl:
    return "egl";
  case Backend::OSMesa:
    return "osmesa";
  }
  return "?";
}

bool displayAvailable() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

namespace detail {
bool loadGl(void* (*loader)(const char*), int& major, int& minor, std::string& why) {
  int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
  if (!version) {
    why = "glad could not load GL entry points";
    return false;
  }
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < 4 || (major == 4 && minor < 5)) {
    const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    why = "driver offers GL " + std::to_string(major) + "." + std::to_string(minor) + " (" + (v ? v : "?") +
          "); Terranaut needs GL 4.5 core (direct state access, compute shaders, clip control)";
    return false;
  }
  return true;
}
} // namespace detail

std::unique_ptr<GlContext> createContext(const ContextRequest& req, ContextError& err) {
  std::vector<Backend> order;
  if (req.backend == Backend::Auto) {
    if (displayAvailable() && !req.headless)
      order.push_back(Backend::Glfw);
    order.push_back(Backend::Egl);
    order.push_back(Backend::OSMesa);
  } else {
    order.push_back(req.backend);
  }
  err = {};
  for (Backend b : order) {
    std::string why;
    std::unique_ptr<GlContext> ctx;
    switch (b) {
    case Backend::Glfw:
      ctx = detail::createGlfwContext(req, why);
      break;
    case Backend::Egl:
      ctx = detail::createEglContext(req, why);
      break;
    case Backend::OSMesa:
      ctx = detail::createOSMesaContext(req, why);
      break;
    case Backend::Auto:
      break;
    }
    if (ctx)
      return ctx;
    std::string line = std::string("terranaut: backend ") + backendName(b) + " failed: " + why;
    std::fprintf(stderr, "%s%s\n", line.c_str(), b != order.back() ? " (trying the next)" : "");
    err.message += (err.message.empty() ? "" : "\n") + line;
  }
  err.exitCode = 4;
  return nullptr;
}

} // namespace terranaut::platform
