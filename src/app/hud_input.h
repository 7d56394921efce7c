// Forwarders from the app's own GLFW callbacks (glfw_input.cpp) to Dear ImGui's GLFW backend, which
// Hud initialises with install_callbacks=false so it never replaces or chains the app's callbacks.
// Each is a no-op while no windowed Hud exists, so the app may call them unconditionally.
#pragma once

struct GLFWwindow;
struct ImGuiContext;

namespace terranaut::app::hud_input {

void key(GLFWwindow* w, int key, int scancode, int action, int mods);
void character(GLFWwindow* w, unsigned int codepoint);
void mouseButton(GLFWwindow* w, int button, int action, int mods);
void scroll(GLFWwindow* w, double dx, double dy);
void windowFocus(GLFWwindow* w, int focused); // the backend requires focus events (imgui 1.86)
void cursorEnter(GLFWwindow* w, int entered);

// True while the free (uncaptured) cursor is over a HUD window, e.g. the pass-timings header: the
// app should then neither capture the cursor on that click nor zoom with the wheel.
bool wantsMouse();

// Set by a windowed Hud for its lifetime: the ImGui context the forwarders feed (null: none).
void setTargetContext(ImGuiContext* context);

} // namespace terranaut::app::hud_input
