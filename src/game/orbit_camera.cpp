// OrbitCamera: yaw/pitch in the tangent frame, basis-built rotation, shoulder offset, sphere-cast
// arm with a swing-up (then a swing round, then a rising pivot) that keeps the minimum distance to the
// helmet, smoothed pivot height.
#include "game/orbit_camera.h"

#include "game/framing.h"
#include "game/planet_controller.h"
#include "planet/world_layout.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace terranaut::game {

void OrbitCamera::reset(glm::vec3 up, glm::vec3 forwardTangent) {
  reference_ = transportTangent(forwardTangent, up, reference_);
  yaw_ = 0.0f;
  pitch_ = kCamDefaultPitch;
  actualDistance_ = distance_;
  lift_ = 0.0f;
  swing_ = 0.0f;
  pivotHeight_ = -1.0f;
  occluded_ = false;
}

void OrbitCamera::look(glm::vec2 d) {
  yaw_ = std::remainder(yaw_ - d.x * kMouseSensitivity, 6.28318530718f);
  pitch_ = std::clamp(pitch_ + d.y * kMouseSensitivity, kCamPitchMin, kCamPitchMax);
}

void OrbitCamera::zoom(float wheelSteps) {
  setDistance(distance_ - wheelSteps * kWheelStep);
}

void OrbitCamera::setYawPitch(float yaw, float pitch) {
  yaw_ = std::remainder(yaw, 6.28318530718f);
  pitch_ = std::clamp(pitch, kCamPitchMin, kCamPitchMax);
}

void OrbitCamera::setDistance(float d) {
  distance_ = std::clamp(d, kCamMinDistance, kCamMaxDistance);
}

glm::vec3 OrbitCamera::moveForward(glm::vec3 up) const {
  glm::vec3 ref = transportTangent(reference_, up, forward_);
  // Positive yaw turns counter-clockwise seen from above (right-hand rule about up).
  return transportTangent(ref * std::cos(yaw_) + glm::cross(up, ref) * std::sin(yaw_), up, ref);
}

glm::vec3 OrbitCamera::moveRight(glm::vec3 up) const {
  return glm::normalize(glm::cross(moveForward(up), up));
}

glm::vec3 OrbitCamera::armDirection(glm::vec3 h, glm::vec3 up, float pitch) const {
  return glm::normalize(-h * std::cos(pitch) + up * std::sin(pitch));
}

float OrbitCamera::castArm(const planet::PlanetDensity& density, glm::vec3 from, glm::vec3 dir,
                           glm::vec3 side, float maxLen) const {
  // The sphere as its centre ray plus four rays on its rim: thin ridges between them are narrower
  // than a density cell, which the trilinear field blurs anyway.
  const glm::vec3 across = glm::normalize(glm::cross(side, dir));
  const glm::vec3 offsets[5] = {glm::vec3(0.0f), side * kCamProbeRadius, -side * kCamProbeRadius,
                                across * kCamProbeRadius, -across * kCamProbeRadius};
  float clear = maxLen;
  for (const glm::vec3& o : offsets) {
    // A rim ray starting inside terrain (the head brushing a wall) says nothing about the arm.
    if (o != glm::vec3(0.0f) && density.sampleDensity(from + o) < 0.0f)
      continue;
    if (auto hit = density.raycast(from + o, dir, maxLen + kCamCollisionMargin))
      clear = std::min(clear, hit->distance - kCamCollisionMargin);
  }
  return std::max(clear, 0.0f);
}

float OrbitCamera::armClear(const planet::PlanetDensity& density, glm::vec3 from, glm::vec3 dir,
                            glm::vec3 side) const {
  // Terrain, and the camera ceiling under the cloud base (src/planet/world_layout.h).
  const float terrain = castArm(density, from, dir, side, distance_);
  return std::min(terrain, std::max(planet::distanceToRadius(from, dir, planet::kCameraCeilingRadius), 0.0f));
}

OrbitCamera::ArmChoice OrbitCamera::searchArm(const planet::PlanetDensity& density, glm::vec3 from,
                                              glm::vec3 h, glm::vec3 up, float minArm) const {
  // The lowest swing up from the player's pitch, then the smallest swing round the head, whose arm is
  // clear for minArm and ends at least minArm from the helmet (an arm swung toward the shoulder side
  // ends nearer to it than its length).
  ArmChoice best;
  for (float swing : {0.0f, 0.6f, -0.6f, 1.2f, -1.2f, 1.9f, -1.9f, 2.5f, -2.5f, 3.14159265f}) {
    const glm::vec3 hs = rotateAbout(h, up, swing);
    const glm::vec3 hsSide = glm::normalize(glm::cross(hs, up));
    for (float l = 0.0f;; l += kCamLiftStep) {
      const float p = std::min(pitch_ + l, std::max(kCamLiftMax, pitch_));
      const glm::vec3 dir = armDirection(hs, up, p);
      const float clear = armClear(density, from, dir, hsSide);
      if (clear >= minArm && glm::length(from + dir * minArm - helmet_) >= minArm - 1e-4f)
        return {true, p - pitch_, swing, clear};
      if (clear > best.clear)
        best = {false, p - pitch_, swing, clear};
      if (p >= kCamLiftMax)
        break;
    }
  }
  return best;
}

void OrbitCamera::update(const planet::PlanetDensity& density, glm::vec3 footPosition, glm::vec3 up,
                         float dt) {
  reference_ = transportTangent(reference_, up, forward_);
  const glm::vec3 h = moveForward(up);
  const glm::vec3 side = glm::normalize(glm::cross(h, up));
  const bool snap = !(dt > 0.0f);

  // Pivot: the head, its height low-passed so stepping over rough ground does not shake the view.
  const float r = glm::length(footPosition);
  helmet_ = up * (r + kLookHeight);
  if (snap || pivotHeight_ < 0.0f) {
    pivotHeight_ = r;
  } else {
    pivotHeight_ += (r - pivotHeight_) * (1.0f - std::exp(-kCamPivotRate * dt));
    pivotHeight_ = std::clamp(pivotHeight_, r - kCamPivotLag, r + kCamPivotLag);
  }

  // Pivots tried in order until one has an arm that fits: the smoothed one, the head itself (the
  // smoothed one lags a landing, up under a ceiling), then points above the head (terrain raised over
  // it, or a pocket too small to back out of: the view rises out of the ground rather than collapse).
  const float minArm = std::min(kCamHelmetMinDistance, distance_);
  ArmChoice choice;
  target_ = up * (pivotHeight_ + kLookHeight);
  glm::vec3 from = target_;
  for (int attempt = 0; attempt < 2 + kCamPivotRiseSteps && !choice.found; ++attempt) {
    if (attempt == 1 && pivotHeight_ == r)
      continue;
    const float height =
        attempt == 0 ? pivotHeight_ : r + kCamPivotRiseStep * static_cast<float>(attempt - 1);
    if (attempt > 0)
      pivotHeight_ = r;
    const glm::vec3 pivot = up * (height + kLookHeight);
    if (density.sampleDensity(pivot) <= 0.0f)
      continue; // inside terrain: nothing to cast from
    // Over the right shoulder, unless terrain stands right there.
    float shoulder = kCamShoulder;
    if (auto hit = density.raycast(pivot, side, kCamShoulder + kCamProbeRadius))
      shoulder = std::max(0.0f, hit->distance - kCamProbeRadius);
    const ArmChoice c = searchArm(density, pivot + side * shoulder, h, up, minArm);
    if (c.found || c.clear > choice.clear || attempt == 0) {
      choice = c;
      target_ = pivot;
      from = pivot + side * shoulder;
    }
  }
  if (!choice.found && density.sampleDensity(position_) > 0.0f &&
      glm::length(position_ - helmet_) >= minArm && !snap) {
    // Nothing fits this step (the head buried for a frame by a brush): hold the last view.
    occluded_ = true;
    return;
  }

  if (snap || choice.swing != swing_ || choice.lift >= lift_) {
    lift_ = choice.lift; // swing up (or round) at once: never show the inside of a hill
    swing_ = choice.swing;
  } else {
    lift_ += (choice.lift - lift_) * (1.0f - std::exp(-kCamLiftReturnRate * dt));
  }

  const glm::vec3 hs = rotateAbout(h, up, swing_);
  const glm::vec3 hsSide = glm::normalize(glm::cross(hs, up));
  glm::vec3 back = armDirection(hs, up, pitch_ + lift_);
  occluded_ = castArm(density, from, back, hsSide, distance_) < distance_ - 1e-4f;
  float allowed = armClear(density, from, back, hsSide);
  if (snap || allowed < actualDistance_) {
    actualDistance_ = allowed; // snap in
  } else {
    actualDistance_ += (allowed - actualDistance_) * (1.0f - std::exp(-kCamReturnRate * dt));
    actualDistance_ = std::max(actualDistance_, std::min(allowed, minArm)); // the ease never starts inside
  }
  position_ = from + back * actualDistance_;
  if (choice.found && (actualDistance_ < minArm || glm::length(position_ - helmet_) < minArm - 1e-4f)) {
    // The eased swing passed through a blocked pitch (terrain above the arm) or ends near the head:
    // hold the chosen clear arm.
    lift_ = choice.lift;
    back = armDirection(hs, up, pitch_ + lift_);
    actualDistance_ = std::max(armClear(density, from, back, hsSide), minArm);
    position_ = from + back * actualDistance_;
  }
  // A ridge thinner than the gaps between the probe's rays can still hold the end point: pull in to air.
  while (density.sampleDensity(position_) < kCamAirDensity && actualDistance_ > minArm) {
    actualDistance_ = std::max(actualDistance_ - 0.1f, minArm);
    position_ = from + back * actualDistance_;
  }

  forward_ = -back;
  right_ = glm::normalize(glm::cross(forward_, up));
  up_ = glm::cross(right_, forward_);
}

float OrbitCamera::astronautFade() const {
  return astronautFadeForDistance(headDistance());
}

glm::mat4 OrbitCamera::view() const {
  glm::mat4 v(1.0f);
  v[0][0] = right_.x;
  v[1][0] = right_.y;
  v[2][0] = right_.z;
  v[0][1] = up_.x;
  v[1][1] = up_.y;
  v[2][1] = up_.z;
  v[0][2] = -forward_.x;
  v[1][2] = -forward_.y;
  v[2][2] = -forward_.z;
  v[3][0] = -glm::dot(right_, position_);
  v[3][1] = -glm::dot(up_, position_);
  v[3][2] = glm::dot(forward_, position_);
  return v;
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  return glm::perspective(kCamFovY, aspect, kCamNear, kCamFar);
}

} // namespace terranaut::game
