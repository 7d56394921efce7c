// InputRecorder: held-state diff plus edges -> the shortest event sequence that rebuilds them.
#include "platform/input_recorder.h"

#include "platform/key_names.h"

#include <algorithm>

namespace terranaut::platform {

// From `wasDown`, emit downs/ups so that InputState::setKey reproduces (pressed, released, down):
// each transition sets one edge, so at most three events (e.g. up, down, up in one step).
void InputRecorder::key(std::uint64_t frame, int k, bool wasDown, bool pressed, bool released, bool down) {
  auto emit = [&](bool d) {
    ScriptEvent ev;
    ev.frame = frame;
    ev.type = ScriptEventType::Key;
    ev.key = k;
    ev.down = d;
    events_.push_back(ev);
  };
  bool cur = wasDown;
  if (cur && released) { // held from before: the up comes first
    emit(cur = false);
    released = false;
  }
  if (!cur && pressed)
    emit(cur = true);
  if (cur && released)
    emit(cur = false); // pressed and released inside this step
  if (cur != down)
    emit(down);
}

void InputRecorder::observe(std::uint64_t frame, const InputState& in, bool live) {
  ++frames_;
  for (int k = 0; k < kMaxKeys; ++k) {
    const bool down = in.keysDown[k], pressed = in.keysPressed[k], released = in.keysReleased[k];
    if (down == last_.keysDown[k] && !pressed && !released)
      continue;
    if (keyName(k).empty() || std::find(ignored_.begin(), ignored_.end(), k) != ignored_.end())
      continue;
    key(frame, k, last_.keysDown[k], pressed, released, down);
    last_.keysDown[k] = down;
  }
  for (int b = 0; b < 2; ++b) {
    const bool down = live && in.buttonDown[b];
    if (down == last_.buttonDown[b])
      continue;
    ScriptEvent ev;
    ev.frame = frame;
    ev.type = ScriptEventType::Button;
    ev.button = static_cast<MouseButton>(b);
    ev.down = down;
    events_.push_back(ev);
    last_.buttonDown[b] = down;
  }
  if (live && in.mouseDelta != glm::vec2(0.0f)) {
    ScriptEvent ev;
    ev.frame = frame;
    ev.type = ScriptEventType::Mouse;
    ev.delta = in.mouseDelta;
    events_.push_back(ev);
  }
  if (in.wheel != 0.0f) {
    ScriptEvent ev;
    ev.frame = frame;
    ev.type = ScriptEventType::Wheel;
    ev.wheel = in.wheel;
    events_.push_back(ev);
  }
}

} // namespace terranaut::platform
