// Locomotion state machine and the clip-speed measurement that keeps feet planted.
#include "astronaut/animation_state_machine.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace terranaut::astronaut {
namespace {

bool nameHasFoot(const std::string& name) {
  std::string s(name);
  for (char& c : s)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return s.find("foot") != std::string::npos;
}

float smoothstep01(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);
}

} // namespace

const char* gaitStateName(GaitState s) {
  switch (s) {
  case GaitState::Idle:
    return "Idle";
  case GaitState::Walk:
    return "Walk";
  case GaitState::Run:
    return "Run";
  case GaitState::Jump:
    return "Jump";
  }
  return "?";
}

float measureClipSpeed(const Model& model, const Clip& clip, int samples) {
  std::vector<int> feet;
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    if (nameHasFoot(model.nodes[i].name))
      feet.push_back(int(i));
  if (feet.empty() && !model.skins.empty())
    for (int j : model.skins[0].joints)
      if (model.nodes[std::size_t(j)].children.empty())
        feet.push_back(j);
  if (feet.empty() || clip.duration <= 0.0f || samples < 8)
    return 0.0f;
  // Positions of every foot over one cycle.
  std::vector<std::vector<glm::vec3>> track(feet.size());
  std::vector<glm::mat4> globals;
  Pose pose = restPose(model);
  for (int s = 0; s <= samples; ++s) {
    sampleClip(model, clip, clip.duration * float(s) / float(samples), Wrap::Clamp, pose);
    evaluateGlobals(model, pose, globals);
    for (std::size_t f = 0; f < feet.size(); ++f)
      track[f].push_back(glm::vec3(globals[std::size_t(feet[f])][3]));
  }
  // A foot is planted while it is near its lowest height; while planted the body moves over it
  // at the ground speed, so the foot moves backwards at that speed in model space.
  double sum = 0.0;
  int count = 0;
  const float dt = clip.duration / float(samples);
  for (const auto& t : track) {
    float lo = t[0].y, hi = t[0].y;
    for (const glm::vec3& p : t)
      lo = std::min(lo, p.y), hi = std::max(hi, p.y);
    const float threshold = lo + 0.05f * (hi - lo) + 1e-5f;
    for (std::size_t s = 1; s < t.size(); ++s) {
      if (t[s].y > threshold || t[s - 1].y > threshold)
        continue;
      sum += glm::length(glm::vec2(t[s].x - t[s - 1].x, t[s].z - t[s - 1].z)) / dt;
      ++count;
    }
  }
  return count ? float(sum / count) : 0.0f;
}

AnimationStateMachine::AnimationStateMachine(const Model& model, StateMachineConfig config)
    : model_(&model), config_(std::move(config)) {
  const std::string* names[4] = {&config_.idleClip, &config_.walkClip, &config_.runClip, &config_.jumpClip};
  for (int i = 0; i < 4; ++i)
    clips_[i] = model.findClip(*names[i]);
  for (int i = 1; i < 4; ++i)
    if (clips_[i] < 0)
      clips_[i] = clips_[0];
  const float configured[4] = {0.0f, config_.walkNaturalSpeed, config_.runNaturalSpeed, 0.0f};
  for (int i = 1; i <= 2; ++i) {
    natural_[i] = configured[i];
    if (natural_[i] <= 0.0f && clips_[i] >= 0)
      natural_[i] = measureClipSpeed(model, model.clips[std::size_t(clips_[i])]);
  }
  pose_ = restPose(model);
  if (clips_[0] >= 0)
    sampleClip(model, model.clips[std::size_t(clips_[0])], 0.0f, Wrap::Loop, pose_);
  from_ = pose_;
  clipPose_ = pose_;
}

float AnimationStateMachine::naturalSpeed(GaitState s) const {
  return natural_[int(s)];
}

float AnimationStateMachine::fadeWeight() const {
  return smoothstep01(fade_);
}

GaitState AnimationStateMachine::choose(const GaitInput& in) const {
  if (state_ == GaitState::Jump) {
    // Finish the one-shot clip (landing) before handing back to locomotion.
    const int c = clips_[int(GaitState::Jump)];
    const float duration = c >= 0 ? model_->clips[std::size_t(c)].duration : 0.0f;
    if (!in.grounded || in.jumping || time_ < duration)
      return GaitState::Jump;
  } else if (in.jumping || !in.grounded) {
    return GaitState::Jump;
  }
  if (in.groundSpeed < config_.idleSpeed)
    return GaitState::Idle;
  return in.running ? GaitState::Run : GaitState::Walk;
}

void AnimationStateMachine::enter(GaitState next) {
  // Walk <-> Run keep the gait phase so the feet stay in step through the crossfade.
  float phase = 0.0f;
  const bool locomotion = (state_ == GaitState::Walk || state_ == GaitState::Run) &&
                          (next == GaitState::Walk || next == GaitState::Run);
  const int cur = clips_[int(state_)], nxt = clips_[int(next)];
  if (locomotion && cur >= 0 && model_->clips[std::size_t(cur)].duration > 0.0f)
    phase = std::fmod(time_ / model_->clips[std::size_t(cur)].duration, 1.0f);
  state_ = next;
  time_ = (locomotion && nxt >= 0) ? phase * model_->clips[std::size_t(nxt)].duration : 0.0f;
  from_ = pose_; // blend from what is on screen now, even mid-crossfade: no pops
  fade_ = 0.0f;
}

void AnimationStateMachine::update(const GaitInput& input, float dt) {
  const GaitState next = choose(input);
  if (next != state_)
    enter(next);
  const int c = clips_[int(state_)];
  const bool locomotion = state_ == GaitState::Walk || state_ == GaitState::Run;
  rate_ = 1.0f;
  if (locomotion && natural_[int(state_)] > 0.0f)
    rate_ = std::clamp(input.groundSpeed / natural_[int(state_)], config_.minRate, config_.maxRate);
  float advance = dt * rate_;
  if (state_ == GaitState::Jump && !input.grounded && config_.jumpHoldTime >= 0.0f &&
      time_ <= config_.jumpHoldTime)
    advance = std::min(advance, config_.jumpHoldTime - time_); // hang in the tuck while airborne
  time_ += advance;
  if (c >= 0) {
    const Clip& clip = model_->clips[std::size_t(c)];
    if (state_ == GaitState::Jump)
      time_ = std::min(time_, clip.duration);
    else if (clip.duration > 0.0f)
      time_ = std::fmod(time_, clip.duration);
    clipPose_ = restPose(*model_);
    sampleClip(*model_, clip, time_, state_ == GaitState::Jump ? Wrap::Clamp : Wrap::Loop, clipPose_);
  } else {
    clipPose_ = restPose(*model_);
  }
  fade_ = config_.crossfadeSeconds > 0.0f ? std::min(1.0f, fade_ + dt / config_.crossfadeSeconds) : 1.0f;
  blendPoses(from_, clipPose_, fadeWeight(), pose_);
}

} // namespace terranaut::astronaut
