// GLFW backend: a resizable window with a GL 4.6 (else 4.5) core context and vsync.
#include "platform/gl_context.h"

#include <GLFW/glfw3.h>

namespace terranaut::platform {
namespace {

class GlfwContext final : public GlContext {
public:
  explicit GlfwContext(GLFWwindow* w) : win_(w) {}
  ~GlfwContext() override {
    glfwDestroyWindow(win_);
    glfwTerminate();
  }
  Backend backend() const override { return Backend::Glfw; }
  std::string detail() const override { return "window"; }
  bool hasWindow() const override { return true; }
  GLFWwindow* window() const override { return win_; }
  glm::ivec2 framebufferSize() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(win_, &w, &h);
    return {w, h};
  }
  void swapBuffers() override { glfwSwapBuffers(win_); }
  bool shouldClose() const override { return glfwWindowShouldClose(win_); }

private:
  GLFWwindow* win_;
};

std::string g_glfwError;
void onGlfwError(int, const char* desc) {
  g_glfwError = desc ? desc : "?";
}

} // namespace

namespace detail {
std::unique_ptr<GlContext> createGlfwContext(const ContextRequest& req, std::string& why) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    why = "glfwInit failed: " + g_glfwError;
    return nullptr;
  }
  GLFWwindow* win = nullptr;
  for (int minor : {6, 5}) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, req.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    if ((win = glfwCreateWindow(req.size.x, req.size.y, req.title.c_str(), nullptr, nullptr)))
      break;
  }
  if (!win) {
    why = "no GL 4.6 or 4.5 core window: " + g_glfwError;
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  auto c = std::make_unique<GlfwContext>(win);
  if (!loadGl(reinterpret_cast<void* (*)(const char*)>(glfwGetProcAddress), c->major, c->minor, why))
    return nullptr;
  return c;
}
} // namespace detail

} // namespace terranaut::platform
