// InputState: the one action layer the simulation reads. Fed by GLFW callbacks (window) or by an
// input script (headless replay); the simulation never asks GLFW directly, so both paths behave alike.
#pragma once

#include <glm/glm.hpp>

#include <bitset>

namespace terranaut::platform {

// Key codes are GLFW's (GLFW_KEY_*), so a script's "W" and a real W key land on the same slot.
inline constexpr int kMaxKeys = 512;

enum class MouseButton { Left = 0, Right = 1 };

struct InputState {
  std::bitset<kMaxKeys> keysDown;
  std::bitset<kMaxKeys> keysPressed;  // went down during this frame (edge)
  std::bitset<kMaxKeys> keysReleased; // went up during this frame (edge)
  bool buttonDown[2] = {false, false};
  bool buttonPressed[2] = {false, false};
  glm::vec2 mouseDelta{0.0f}; // pixels accumulated since the last frame
  float wheel = 0.0f;         // wheel steps accumulated since the last frame
  bool cursorCaptured = false;

  bool down(int key) const { return key >= 0 && key < kMaxKeys && keysDown[key]; }
  bool pressed(int key) const { return key >= 0 && key < kMaxKeys && keysPressed[key]; }
  bool button(MouseButton b) const { return buttonDown[static_cast<int>(b)]; }

  void setKey(int key, bool isDown) {
    if (key < 0 || key >= kMaxKeys)
      return;
    if (isDown && !keysDown[key])
      keysPressed[key] = true;
    if (!isDown && keysDown[key])
      keysReleased[key] = true;
    keysDown[key] = isDown;
  }
  void setButton(MouseButton b, bool isDown) {
    int i = static_cast<int>(b);
    if (isDown && !buttonDown[i])
      buttonPressed[i] = true;
    buttonDown[i] = isDown;
  }
  // Called after the simulation consumed a frame: edges and deltas reset, held state stays.
  void endFrame() {
    keysPressed.reset();
    keysReleased.reset();
    buttonPressed[0] = buttonPressed[1] = false;
    mouseDelta = glm::vec2(0.0f);
    wheel = 0.0f;
  }
};

} // namespace terranaut::platform
