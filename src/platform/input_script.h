// Input scripts: headless replay of keys, mouse motion, buttons and wheel, one event per line, fed
// into the same InputState the GLFW callbacks fill so scripted and live play run the same code.
//
// Format (one event per line; '#' starts a comment, full-line or trailing; blank lines are fine):
//   <frame> key <NAME> down|up        NAME as GLFW spells it without GLFW_KEY_ (W, LEFT_SHIFT, F1)
//   <frame> mouse <dx> <dy>           cursor motion in pixels (floats), added to mouseDelta
//   <frame> button left|right down|up
//   <frame> wheel <steps>             wheel steps (float), added to wheel
// Frames are non-negative integers in any order; events are sorted stably by frame, so events of
// one frame keep their file order.
#pragma once

#include "platform/input_state.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace terranaut::platform {

enum class ScriptEventType { Key, Mouse, Button, Wheel };

struct ScriptEvent {
  std::uint64_t frame = 0;
  ScriptEventType type = ScriptEventType::Key;
  int key = 0;                            // Key: GLFW_KEY_* code
  MouseButton button = MouseButton::Left; // Button
  bool down = false;                      // Key, Button
  glm::vec2 delta{0.0f};                  // Mouse
  float wheel = 0.0f;                     // Wheel
  int line = 0;                           // 1-based source line, for messages
};

struct InputScript {
  std::string source;              // file name (or label) used in messages
  std::vector<ScriptEvent> events; // sorted stably by frame
  std::uint64_t lastFrame() const { return events.empty() ? 0 : events.back().frame; }
};

// Either a script or an error "<source>:<line>: <problem>" (first problem only).
struct InputScriptResult {
  InputScript script;
  std::string error;
  bool ok() const { return error.empty(); }
};

// Scripts are small (bench.txt is 2 KiB); a bigger file is refused before it is read.
inline constexpr std::uint64_t kMaxInputScriptBytes = 16ull << 20;

InputScriptResult parseInputScript(std::string_view text, std::string_view sourceName);
// A file that cannot be read (missing, not a regular file, over kMaxInputScriptBytes) is an error
// "<path>: cannot read input script: <why>".
InputScriptResult loadInputScript(const std::filesystem::path& path);

// Replays a script into an InputState. The player keeps a cursor: apply(f) applies every event with
// frame <= f not applied yet, so calling it once per simulated frame applies exactly frame f's
// events, and a skipped frame's events are not lost. Call state.endFrame() after the simulation
// consumed the frame, as the live path does.
class ScriptPlayer {
public:
  explicit ScriptPlayer(InputScript script) : script_(std::move(script)) {}

  // Returns the number of events applied.
  std::size_t apply(std::uint64_t frame, InputState& state);
  bool finished() const { return next_ >= script_.events.size(); }
  void rewind() { next_ = 0; }
  const InputScript& script() const { return script_; }

private:
  InputScript script_;
  std::size_t next_ = 0;
};

} // namespace terranaut::platform
