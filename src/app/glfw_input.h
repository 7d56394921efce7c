// Feeds GLFW window events into the InputState action layer: keys, buttons, cursor deltas (only
// while captured: first click captures, Esc releases), wheel, and framebuffer resizes.
#pragma once

#include "platform/input_state.h"

#include <glm/glm.hpp>

struct GLFWwindow;

namespace terranaut::app {

class GlfwInput {
public:
  GlfwInput(GLFWwindow* window, platform::InputState& state);
  bool consumeResize(glm::ivec2& size); // true once after each framebuffer resize
  void capture();                       // as the first click does: hide the cursor, mouse steers

private:
  static void onKey(GLFWwindow*, int key, int scancode, int action, int mods);
  static void onButton(GLFWwindow*, int button, int action, int mods);
  static void onCursor(GLFWwindow*, double x, double y);
  static void onScroll(GLFWwindow*, double dx, double dy);
  static void onResize(GLFWwindow*, int w, int h);
  GLFWwindow* win_;
  platform::InputState& state_;
  glm::dvec2 last_{0.0};
  bool haveLast_ = false;
  bool resized_ = false;
  glm::ivec2 size_{0};
};

} // namespace terranaut::app
