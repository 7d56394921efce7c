// make_astronaut: Idle / Walk / Run / Jump as functions of time, baked to 30 keys per second.
// Legs are solved with planar two-bone IK so planted feet stay fixed while the body moves over
// them at exactly the clip's design speed (the state machine measures it back from the clip).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/gtc/constants.hpp>

#include "rig.h"

namespace terranaut::make_astronaut {
namespace {

constexpr float kPi = glm::pi<float>();
constexpr float kTwoPi = glm::two_pi<float>();
constexpr float kKeysPerSecond = 30.0f;

using Rotations = std::array<glm::quat, kJointCount>;

// Rotations about X: "swing" turns a downward-pointing limb forwards (+Z), "lean" tips an upward
// chain forwards.
glm::quat swing(float a) {
  return glm::angleAxis(-a, glm::vec3(1, 0, 0));
}
glm::quat lean(float a) {
  return glm::angleAxis(a, glm::vec3(1, 0, 0));
}
glm::quat yaw(float a) {
  return glm::angleAxis(a, glm::vec3(0, 1, 0));
}

float smooth(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);
}

// Piecewise smooth curve through (time, value) keys, flat before the first and after the last.
float track(std::initializer_list<std::pair<float, float>> keys, float t) {
  auto it = keys.begin();
  if (t <= it->first)
    return it->second;
  for (auto next = it + 1; next != keys.end(); ++it, ++next)
    if (t <= next->first)
      return it->second + (next->second - it->second) * smooth((t - it->first) / (next->first - it->first));
  return (keys.end() - 1)->second;
}

struct Frame {
  Rotations r;
  glm::vec3 hipsOffset{0.0f};
  Frame() { r.fill(glm::quat(1, 0, 0, 0)); }
};

// Two-bone IK in the leg's sagittal plane: ankle target in model space, hips moved by hipsOffset
// (hips never rotate, so the hip joint is its bind position plus that offset). Foot stays flat
// in model space plus `footPitch` (toe up when positive).
void solveLeg(Frame& f, int side, glm::vec3 ankle, float footPitch) {
  const int up = side == 0 ? kUpperLegL : kUpperLegR;
  const auto& J = joints();
  const glm::vec3 hip = J[std::size_t(up)].position + f.hipsOffset;
  const float l1 = glm::length(J[std::size_t(up)].position - J[std::size_t(up + 1)].position);
  const float l2 = glm::length(J[std::size_t(up + 1)].position - J[std::size_t(up + 2)].position);
  const glm::vec2 d(ankle.z - hip.z, hip.y - ankle.y); // (forward, down)
  const float dist = std::clamp(glm::length(d), std::abs(l1 - l2) + 1e-3f, (l1 + l2) * 0.9995f);
  const float phi = std::atan2(d.x, d.y);
  const float alpha = std::acos(std::clamp((l1 * l1 + dist * dist - l2 * l2) / (2 * l1 * dist), -1.0f, 1.0f));
  const float inner = std::acos(std::clamp((l1 * l1 + l2 * l2 - dist * dist) / (2 * l1 * l2), -1.0f, 1.0f));
  const float thigh = phi + alpha, knee = -(kPi - inner);
  f.r[std::size_t(up)] = swing(thigh);
  f.r[std::size_t(up + 1)] = swing(knee);
  f.r[std::size_t(up + 2)] = swing(-(thigh + knee) - footPitch);
}

// Foot path for a cyclic gait: stance (duty fraction) slides back at `speed`, swing arcs forward.
glm::vec3 gaitAnkle(int side, float phase, float duty, float speed, float period, float centre, float lift) {
  const float x = side == 0 ? 0.10f : -0.10f;
  float p = phase + (side == 0 ? 0.0f : 0.5f);
  p -= std::floor(p);
  const float excursion = speed * duty * period;
  const float front = centre + excursion * 0.5f, back = centre - excursion * 0.5f;
  if (p < duty)
    return {x, 0.11f, front - excursion * (p / duty)};
  const float s = (p - duty) / (1.0f - duty);
  const float ease = s - std::sin(kTwoPi * s) / kTwoPi; // zero velocity at lift-off and touch-down
  return {x, 0.11f + lift * std::sin(kPi * s), back + (front - back) * ease};
}

float swingPhase(int side, float phase, float duty) {
  float p = phase + (side == 0 ? 0.0f : 0.5f);
  p -= std::floor(p);
  return p < duty ? -1.0f : (p - duty) / (1.0f - duty);
}

struct GaitParams {
  float period, speed, duty, centre, lift, hipsDrop, bob, bobPhase, armSwing, elbow, lean, twist;
};

Frame gaitFrame(const GaitParams& g, float t) {
  Frame f;
  const float phase = t / g.period;
  f.hipsOffset.y = g.hipsDrop + g.bob * std::cos(2.0f * kTwoPi * (phase - g.bobPhase));
  for (int side = 0; side < 2; ++side) {
    const float s = swingPhase(side, phase, g.duty);
    solveLeg(f, side, gaitAnkle(side, phase, g.duty, g.speed, g.period, g.centre, g.lift),
             s < 0 ? 0.0f : 0.3f * std::sin(kPi * s));
  }
  // Arms swing against the legs: the left leg is in front at phase 0, so the left arm is back.
  const float c = std::cos(kTwoPi * phase);
  f.r[kUpperArmL] = swing(-g.armSwing * c) * glm::angleAxis(0.08f, glm::vec3(0, 0, 1));
  f.r[kUpperArmR] = swing(g.armSwing * c) * glm::angleAxis(-0.08f, glm::vec3(0, 0, 1));
  f.r[kLowerArmL] = swing(g.elbow * (1.0f - 0.25f * c));
  f.r[kLowerArmR] = swing(g.elbow * (1.0f + 0.25f * c));
  f.r[kSpine] = lean(g.lean * 0.6f) * yaw(g.twist * c);
  f.r[kChest] = lean(g.lean * 0.4f) * yaw(g.twist * c * 0.5f);
  f.r[kNeck] = lean(-g.lean * 0.5f) * yaw(-g.twist * c * 0.75f); // keep the gaze level and forward
  f.r[kHead] = lean(-g.lean * 0.4f) * yaw(-g.twist * c * 0.75f);
  return f;
}

Frame idleFrame(float t, float period) {
  Frame f;
  const float p = kTwoPi * t / period;
  f.hipsOffset.y = -0.015f + 0.006f * std::sin(2.0f * p); // breathing, knees soft
  for (int side = 0; side < 2; ++side)
    solveLeg(f, side, {side == 0 ? 0.10f : -0.10f, 0.11f, 0.0f}, 0.0f);
  f.r[kChest] = lean(0.02f * std::sin(2.0f * p));
  f.r[kSpine] = yaw(0.04f * std::sin(p));
  f.r[kHead] = yaw(0.35f * std::sin(p)) * lean(0.06f * std::sin(3.0f * p)); // looks around
  f.r[kUpperArmL] = swing(0.05f * std::sin(p)) * glm::angleAxis(0.1f, glm::vec3(0, 0, 1));
  f.r[kUpperArmR] = swing(-0.05f * std::sin(p)) * glm::angleAxis(-0.1f, glm::vec3(0, 0, 1));
  f.r[kLowerArmL] = f.r[kLowerArmR] = swing(0.2f + 0.03f * std::sin(2.0f * p));
  return f;
}

// One-shot jump: crouch, take off, tuck (held by the state machine while airborne), land, recover.
Frame jumpFrame(float t) {
  Frame f;
  f.hipsOffset.y = track(
      {{0.0f, -0.015f}, {0.15f, -0.2f}, {0.3f, 0.02f}, {0.7f, 0.0f}, {0.85f, -0.18f}, {1.1f, -0.015f}}, t);
  const float footLift = track({{0.3f, 0.0f}, {0.5f, 0.3f}, {0.6f, 0.3f}, {0.72f, 0.0f}}, t);
  const float footFwd = track({{0.3f, 0.0f}, {0.5f, 0.08f}, {0.6f, 0.08f}, {0.72f, 0.0f}}, t);
  const float toe = track({{0.15f, 0.0f}, {0.3f, -0.5f}, {0.45f, 0.0f}}, t);
  for (int side = 0; side < 2; ++side)
    solveLeg(f, side, {side == 0 ? 0.10f : -0.10f, 0.11f + footLift, footFwd}, toe);
  const float arms =
      track({{0.0f, 0.05f}, {0.15f, -0.7f}, {0.32f, 2.3f}, {0.55f, 1.0f}, {0.8f, 0.4f}, {1.1f, 0.05f}}, t);
  const float spine =
      track({{0.0f, 0.0f}, {0.15f, 0.35f}, {0.3f, -0.05f}, {0.5f, 0.25f}, {0.85f, 0.3f}, {1.1f, 0.0f}}, t);
  f.r[kUpperArmL] = swing(arms) * glm::angleAxis(0.1f, glm::vec3(0, 0, 1));
  f.r[kUpperArmR] = swing(arms) * glm::angleAxis(-0.1f, glm::vec3(0, 0, 1));
  f.r[kLowerArmL] = f.r[kLowerArmR] = swing(0.2f + 0.4f * std::max(0.0f, arms) / 2.3f);
  f.r[kSpine] = lean(spine * 0.6f);
  f.r[kChest] = lean(spine * 0.4f);
  f.r[kHead] = lean(-spine * 0.6f);
  return f;
}

template <class Fn> BakedClip bake(const char* name, float duration, bool loop, Fn frameAt) {
  BakedClip clip;
  clip.name = name;
  const int n = int(std::lround(duration * kKeysPerSecond));
  for (int k = 0; k <= n; ++k) {
    const float t = duration * float(k) / float(n);
    Frame f = frameAt(loop && k == n ? 0.0f : t); // exact seam: the last key repeats the first
    clip.times.push_back(t);
    for (int j = 0; j < kJointCount; ++j) {
      glm::quat q = glm::normalize(f.r[std::size_t(j)]);
      if (k > 0 && glm::dot(q, clip.rotations.back()[std::size_t(j)]) < 0.0f)
        q = -q; // keep keys on one hemisphere
      f.r[std::size_t(j)] = q;
    }
    clip.rotations.push_back(f.r);
    clip.hipsTranslation.push_back(joints()[kHips].position + f.hipsOffset);
  }
  if (loop) { // the sign flips above may have left the seam key on the other hemisphere
    clip.rotations.back() = clip.rotations.front();
  }
  return clip;
}

} // namespace

const GaitParams kWalk{1.1f, 0.8f, 0.6f, 0.0f, 0.09f, -0.06f, 0.012f, 0.3f, 0.35f, 0.3f, 0.04f, 0.08f};
const GaitParams kRun{0.7f, 2.5f, 0.35f, 0.03f, 0.2f, -0.1f, -0.025f, 0.175f, 0.75f, 1.3f, 0.22f, 0.14f};

std::vector<BakedClip> buildClips() {
  std::vector<BakedClip> clips;
  clips.push_back(bake("Idle", 4.0f, true, [](float t) { return idleFrame(t, 4.0f); }));
  clips.push_back(bake("Walk", kWalk.period, true, [](float t) { return gaitFrame(kWalk, t); }));
  clips.push_back(bake("Run", kRun.period, true, [](float t) { return gaitFrame(kRun, t); }));
  clips.push_back(bake("Jump", 1.1f, false, [](float t) { return jumpFrame(t); }));
  return clips;
}

} // namespace terranaut::make_astronaut
