// OrbitCamera: yaw/pitch in the tangent frame, basis-built rotation, shoulder offset, sphere-cast
// arm with a swing-up that keeps the minimum distance, smoothed pivot height.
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

void OrbitCamera::update(const planet::PlanetDensity& density, glm::vec3 footPosition, glm::vec3 up,
                         float dt) {
  reference_ = transportTangent(reference_, up, forward_);
  const glm::vec3 h = moveForward(up);
  const glm::vec3 side = glm::normalize(glm::cross(h, up));
  const bool snap = !(dt > 0.0f);

  // Pivot: the head, its height low-passed so stepping over rough ground does not shake the view.
  const float r = glm::length(footPosition);
  if (snap || pivotHeight_ < 0.0f) {
    pivotHeight_ = r;
  } else {
    pivotHeight_ += (r - pivotHeight_) * (1.0f - std::exp(-kCamPivotRate * dt));
    pivotHeight_ = std::clamp(pivotHeight_, r - kCamPivotLag, r + kCamPivotLag);
  }
  target_ = up * (pivotHeight_ + kLookHeight);

  // The lowest swing up (from the player's pitch) that leaves the arm at least the minimum length;
  // if no pitch does (a wall right behind the head), the arm also swings round the head. If nothing
  // fits round the smoothed pivot (it lags a landing, up under a ceiling), the pivot snaps to the head.
  const float minArm = std::min(kCamHelmetMinDistance, distance_);
  float neededLift = 0.0f, neededSwing = 0.0f;
  bool found = false;
  glm::vec3 from = target_;
  for (int attempt = 0; attempt < 2 && !found; ++attempt) {
    if (attempt == 1) {
      if (pivotHeight_ == r)
        break;
      pivotHeight_ = r;
      target_ = up * (pivotHeight_ + kLookHeight);
    }
    // Over the right shoulder, unless terrain stands right there.
    float shoulder = kCamShoulder;
    if (auto hit = density.raycast(target_, side, kCamShoulder + kCamProbeRadius))
      shoulder = std::max(0.0f, hit->distance - kCamProbeRadius);
    from = target_ + side * shoulder;
    float best = -1.0f;
    for (float swing : {0.0f, 0.6f, -0.6f, 1.2f, -1.2f, 1.9f, -1.9f, 3.14159265f}) {
      const glm::vec3 hs = rotateAbout(h, up, swing);
      for (float l = 0.0f; !found; l += kCamLiftStep) {
        const float p = std::min(pitch_ + l, std::max(kCamLiftMax, pitch_));
        const glm::vec3 dir = armDirection(hs, up, p);
        const float clear = castArm(density, from, dir, glm::normalize(glm::cross(hs, up)), distance_);
        // Measured to the head: an arm swung toward the shoulder side ends nearer to it than its length.
        if (glm::length(from + dir * std::min(clear, minArm) - target_) >= minArm - 1e-4f && clear >= minArm)
          found = true;
        if (found || clear > best)
          best = clear, neededLift = p - pitch_, neededSwing = swing;
        if (p >= kCamLiftMax)
          break;
      }
      if (found)
        break;
    }
  }
  if (snap || neededSwing != swing_ || neededLift >= lift_) {
    lift_ = neededLift; // swing up (or round) at once: never show the inside of a hill
    swing_ = neededSwing;
  } else {
    lift_ += (neededLift - lift_) * (1.0f - std::exp(-kCamLiftReturnRate * dt));
  }

  const glm::vec3 hs = rotateAbout(h, up, swing_);
  const glm::vec3 hsSide = glm::normalize(glm::cross(hs, up));
  glm::vec3 back = armDirection(hs, up, pitch_ + lift_);
  float allowed = castArm(density, from, back, hsSide, distance_);
  if (found && allowed < minArm) {
    // Easing down passed through a blocked pitch (terrain above the arm): hold the lowest clear one.
    lift_ = neededLift;
    back = armDirection(hs, up, pitch_ + lift_);
    allowed = castArm(density, from, back, hsSide, distance_);
  }
  occluded_ = allowed < distance_ - 1e-4f;
  // Stay under the cloud base (src/planet/world_layout.h): pull in along the same arm.
  allowed = std::min(allowed, std::max(planet::distanceToRadius(from, back, planet::kCameraCeilingRadius), 0.0f));
  if (snap || allowed < actualDistance_) {
    actualDistance_ = allowed; // snap in
  } else {
    actualDistance_ += (allowed - actualDistance_) * (1.0f - std::exp(-kCamReturnRate * dt));
    actualDistance_ = std::max(actualDistance_, std::min(allowed, minArm)); // the ease never starts inside
  }

  position_ = from + back * actualDistance_;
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
