// InputRecorder: turns the InputState the simulation consumed at each fixed step back into input-script
// events (input_script.h), so replaying them rebuilds the same state bit for bit: held keys and
// buttons, their pressed/released edges (a tap inside one step becomes "down" + "up" on that frame),
// and the step's summed mouse delta and wheel as one line each.
#pragma once

#include "platform/input_script.h"
#include "platform/input_state.h"

#include <cstdint>
#include <vector>

namespace terranaut::platform {

class InputRecorder {
public:
  // `ignoredKeys`: keys that drive the recorder or the app itself (F6), never written.
  explicit InputRecorder(std::vector<int> ignoredKeys = {}) : ignored_(std::move(ignoredKeys)) {}

  // Call once per simulation step, just before the step, with the state it reads. `live` is whether
  // mouse look and brush buttons apply this step (window: cursor captured; headless: always): when
  // they do not, the recording holds what the simulation saw (no motion, buttons up), because a
  // replay is always live.
  void observe(std::uint64_t frame, const InputState& state, bool live);

  const std::vector<ScriptEvent>& events() const { return events_; }
  std::uint64_t framesObserved() const { return frames_; }

private:
  void key(std::uint64_t frame, int k, bool wasDown, bool pressed, bool released, bool down);
  std::vector<int> ignored_;
  std::vector<ScriptEvent> events_;
  InputState last_; // held state after the previous observed step
  std::uint64_t frames_ = 0;
};

} // namespace terranaut::platform
