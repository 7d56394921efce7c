// SessionTools: the app loop's session extras (issue 18), kept out of app.cpp so both loops only call
// beforeStep / afterFrame / finish:
//  - the input recorder: every step's input is logged from frame 0 (a replay starts from a fresh
//    world, so a recording needs everything before it too); --record FILE writes it at the end, F6
//    starts/stops a recording (written when it stops), the HUD shows REC;
//  - --screenshot-every N DIR: DIR/frame_NNNNNN.png after every Nth step's frame;
//  - --timedemo: the per-frame wall clock and the summary line + JSON;
//  - a replayed recording: its end line's state hash checked against the run's.
#pragma once

#include "app/options.h"
#include "app/replay_script.h"
#include "app/scene.h"
#include "platform/input_recorder.h"

#include <glm/glm.hpp>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace terranaut::app {

class SessionTools {
public:
  // Before any context exists: every issue-18 output must be writable now, never found unwritable at
  // the end of a long session. false + a one-line reason (the caller exits 2).
  static bool checkOutputs(const Options& opt, std::string& why);

  // timing: "gpu-queries" or "finish-cpu" (llvmpipe), as --bench names it.
  // grid, quality: the resolved density size and quality preset, which the header records.
  SessionTools(const Options& opt, glm::ivec2 size, int grid, std::string quality, std::string backend,
               std::string renderer, std::string timing);

  // The script this run replays (null: none); warns once about header fields that differ.
  void setReplay(const ReplayScript* replay);
  // Frames a headless run does when --frames is not given: a recording's own length, a timedemo's
  // script length; nullopt: the caller's default.
  std::optional<std::uint64_t> defaultFrames() const;

  void startClock() { start_ = last_ = Clock::now(); } // the timedemo's first frame starts here
  // Just before simulation step `frame` (0-based) reads `input`: F6, then the recorder. `live`: mouse
  // look and brush apply this step.
  void beforeStep(std::uint64_t frame, const platform::InputState& input, bool live, Scene& scene);
  // After a frame was rendered (HUD included) with `frames` steps done.
  bool afterFrame(std::uint64_t frames, Scene& scene, glm::ivec2 size, std::string& error);
  // After the last frame: writes an active recording, prints the timedemo report, checks a replay's
  // hash. false + message when an output cannot be written.
  bool finish(std::uint64_t frames, Scene& scene, std::string& error);

private:
  using Clock = std::chrono::steady_clock;
  bool startRecording(std::uint64_t frame, std::string& why);
  bool stopRecording(std::uint64_t frames, const Scene& scene, std::string& error);
  std::string nextRecordPath() const;
  void say(const std::string& message);
  void timedemoReport(std::uint64_t frames, Scene& scene) const;

  const Options& opt_;
  glm::ivec2 size_;
  int grid_;
  std::string quality_;
  std::string backend_, renderer_, timing_;
  const ReplayScript* replay_ = nullptr;
  platform::InputRecorder recorder_;
  bool recording_ = false;
  std::uint64_t recFrom_ = 0;
  int recordings_ = 0;      // files written so far: the second one gets "-2" before the extension
  std::string defaultBase_; // F6 without --record: terranaut-rec-<UTC time>.txt in the working directory
  AppStatus status_;
  int messageFrames_ = 0;
  std::uint64_t shotFrames_ = 0; // steps done at the last --screenshot-every image
  std::vector<double> frameMs_;
  Clock::time_point start_, last_;
};

} // namespace terranaut::app
