// GLFW -> ImGui forwarding for the windowed HUD (see hud_input.h).
#include "app/hud_input.h"

#include "imgui.h"
#include "imgui_impl_glfw.h"

namespace terranaut::app::hud_input {

namespace {
ImGuiContext* gTarget = nullptr;

// GLFW calls back from glfwPollEvents, outside Hud::render, so the HUD's context is made current
// for the forwarded call only and the caller's current context is put back afterwards.
template <class F> void forward(F&& f) {
  if (!gTarget)
    return;
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(gTarget);
  f();
  ImGui::SetCurrentContext(previous);
}
} // namespace

void setTargetContext(ImGuiContext* context) {
  gTarget = context;
}

void key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  forward([&] { ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods); });
}
void character(GLFWwindow* w, unsigned int codepoint) {
  forward([&] { ImGui_ImplGlfw_CharCallback(w, codepoint); });
}
void mouseButton(GLFWwindow* w, int button, int action, int mods) {
  forward([&] { ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods); });
}
void scroll(GLFWwindow* w, double dx, double dy) {
  forward([&] { ImGui_ImplGlfw_ScrollCallback(w, dx, dy); });
}
void windowFocus(GLFWwindow* w, int focused) {
  forward([&] { ImGui_ImplGlfw_WindowFocusCallback(w, focused); });
}
void cursorEnter(GLFWwindow* w, int entered) {
  forward([&] { ImGui_ImplGlfw_CursorEnterCallback(w, entered); });
}

bool wantsMouse() {
  bool wants = false;
  forward([&] { wants = ImGui::GetIO().WantCaptureMouse; });
  return wants;
}

} // namespace terranaut::app::hud_input
