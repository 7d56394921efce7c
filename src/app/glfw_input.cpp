// GLFW callbacks -> InputState.
#include "app/glfw_input.h"

#include "app/hud_input.h"

#include <GLFW/glfw3.h>

namespace terranaut::app {

GlfwInput::GlfwInput(GLFWwindow* window, platform::InputState& state) : win_(window), state_(state) {
  glfwSetWindowUserPointer(win_, this);
  glfwSetKeyCallback(win_, onKey);
  glfwSetMouseButtonCallback(win_, onButton);
  glfwSetCursorPosCallback(win_, onCursor);
  glfwSetScrollCallback(win_, onScroll);
  glfwSetFramebufferSizeCallback(win_, onResize);
  // ImGui's GLFW backend runs without its own callbacks; these forward what it needs.
  glfwSetCharCallback(win_, [](GLFWwindow* w, unsigned c) { hud_input::character(w, c); });
  glfwSetWindowFocusCallback(win_, [](GLFWwindow* w, int f) { hud_input::windowFocus(w, f); });
  glfwSetCursorEnterCallback(win_, [](GLFWwindow* w, int e) { hud_input::cursorEnter(w, e); });
}

static GlfwInput* self(GLFWwindow* w) {
  return static_cast<GlfwInput*>(glfwGetWindowUserPointer(w));
}

void GlfwInput::onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
  hud_input::key(w, key, scancode, action, mods);
  auto* s = self(w);
  if (action == GLFW_REPEAT)
    return;
  s->state_.setKey(key, action == GLFW_PRESS);
  if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS && s->state_.cursorCaptured) {
    glfwSetInputMode(w, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
    s->state_.cursorCaptured = false;
  }
}

void GlfwInput::capture() {
  glfwSetInputMode(win_, GLFW_CURSOR, GLFW_CURSOR_DISABLED);
  state_.cursorCaptured = true;
  haveLast_ = false;
}

void GlfwInput::onButton(GLFWwindow* w, int button, int action, int mods) {
  hud_input::mouseButton(w, button, action, mods);
  auto* s = self(w);
  if (!s->state_.cursorCaptured) {
    // The first click only captures the cursor (unless it lands on a HUD panel); it does not sculpt.
    if (action == GLFW_PRESS && !hud_input::wantsMouse())
      s->capture();
    return;
  }
  if (button == GLFW_MOUSE_BUTTON_LEFT)
    s->state_.setButton(platform::MouseButton::Left, action == GLFW_PRESS);
  if (button == GLFW_MOUSE_BUTTON_RIGHT)
    s->state_.setButton(platform::MouseButton::Right, action == GLFW_PRESS);
}

void GlfwInput::onCursor(GLFWwindow* w, double x, double y) {
  auto* s = self(w);
  glm::dvec2 p(x, y);
  if (s->state_.cursorCaptured && s->haveLast_)
    s->state_.mouseDelta += glm::vec2(p - s->last_);
  s->last_ = p;
  s->haveLast_ = true;
}

void GlfwInput::onScroll(GLFWwindow* w, double dx, double dy) {
  hud_input::scroll(w, dx, dy);
  if (!self(w)->state_.cursorCaptured && hud_input::wantsMouse())
    return;
  self(w)->state_.wheel += static_cast<float>(dy);
}

void GlfwInput::onResize(GLFWwindow* w, int width, int height) {
  auto* s = self(w);
  s->resized_ = true;
  s->size_ = {width, height};
}

bool GlfwInput::consumeResize(glm::ivec2& size) {
  if (!resized_)
    return false;
  resized_ = false;
  size = size_;
  return true;
}

} // namespace terranaut::app
