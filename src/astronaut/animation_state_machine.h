// Idle / Walk / Run / Jump locomotion state machine: picks the clip from the gait the controller
// reports, scales Walk/Run playback by ground speed so planted feet don't slide, and crossfades
// between states. Deterministic: the only clock is the dt passed to update().
#pragma once
#include <string>

#include "astronaut/animation.h"
#include "astronaut/model.h"

namespace terranaut::astronaut {

enum class GaitState { Idle, Walk, Run, Jump };
const char* gaitStateName(GaitState s);

struct GaitInput {
  bool grounded = true;
  bool jumping = false;     // take-off requested / ascending
  float groundSpeed = 0.0f; // tangential speed over the ground, units per second
  bool running = false;     // run modifier held
};

struct StateMachineConfig {
  std::string idleClip = "Idle", walkClip = "Walk", runClip = "Run", jumpClip = "Jump";
  float crossfadeSeconds = 0.2f;
  float idleSpeed = 0.1f; // below this ground speed the figure idles
  float minRate = 0.25f, maxRate = 3.0f;
  float walkNaturalSpeed = 0.0f; // units/s the Walk clip covers at rate 1; 0: measure from the clip
  float runNaturalSpeed = 0.0f;
  float jumpHoldTime = 0.55f; // Jump clip time to hold while still airborne (the tuck); < 0: never hold
};

// Ground speed a locomotion clip implies at rate 1: the mean horizontal speed of the planted foot
// (foot joints found by name, "foot", else the skin's leaf joints) in model space. 0 when the clip
// has no measurable contact.
float measureClipSpeed(const Model& model, const Clip& clip, int samples = 240);

class AnimationStateMachine {
public:
  // Keeps a reference to `model`, which must outlive the state machine. Missing clips fall back
  // to Idle, then to the rest pose.
  explicit AnimationStateMachine(const Model& model, StateMachineConfig config = {});

  void update(const GaitInput& input, float dt);

  const Pose& pose() const { return pose_; }
  GaitState state() const { return state_; }
  float fadeWeight() const; // weight of the current state's clip in the output (1 = no crossfade)
  float playbackRate() const { return rate_; }
  float clipTime() const { return time_; }
  float naturalSpeed(GaitState s) const;
  int clipIndex(GaitState s) const { return clips_[int(s)]; }

private:
  GaitState choose(const GaitInput& input) const;
  void enter(GaitState next);

  const Model* model_;
  StateMachineConfig config_;
  int clips_[4];
  float natural_[4] = {0, 0, 0, 0};
  GaitState state_ = GaitState::Idle;
  float time_ = 0.0f;
  float rate_ = 1.0f;
  float fade_ = 1.0f; // crossfade progress 0..1
  Pose from_;         // output pose frozen when the current crossfade began
  Pose clipPose_;
  Pose pose_;
};

} // namespace terranaut::astronaut
