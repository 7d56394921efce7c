// OrbitCamera: yaw/pitch in the tangent frame, basis-built rotation, occlusion pull-in.
#include "game/orbit_camera.h"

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
  occluded_ = false;
}

void OrbitCamera::look(glm::vec2 d) {
  yaw_ = std::remainder(yaw_ - d.x * kMouseSensitivity, 6.28318530718f);
  pitch_ = std::clamp(pitch_ + d.y * kMouseSensitivity, kCamPitchMin, kCamPitchMax);
}

void OrbitCamera::zoom(float wheelSteps) { setDistance(distance_ - wheelSteps * kWheelStep); }

void OrbitCamera::setYawPitch(float yaw, float pitch) {
  yaw_ = std::remainder(yaw, 6.28318530718f);
  pitch_ = std::clamp(pitch, kCamPitchMin, kCamPitchMax);
}

void OrbitCamera::setDistance(float d) { distance_ = std::clamp(d, kCamMinDistance, kCamMaxDistance); }

glm::vec3 OrbitCamera::moveForward(glm::vec3 up) const {
  glm::vec3 ref = transportTangent(reference_, up, forward_);
  // Positive yaw turns counter-clockwise seen from above (right-hand rule about up).
  return transportTangent(ref * std::cos(yaw_) + glm::cross(up, ref) * std::sin(yaw_), up, ref);
}

glm::vec3 OrbitCamera::moveRight(glm::vec3 up) const { return glm::normalize(glm::cross(moveForward(up), up)); }

void OrbitCamera::update(const planet::PlanetDensity& density, glm::vec3 footPosition, glm::vec3 up, float dt) {
  reference_ = transportTangent(reference_, up, forward_);
  const glm::vec3 h = moveForward(up);
  const glm::vec3 back = glm::normalize(-h * std::cos(pitch_) + up * std::sin(pitch_));
  target_ = footPosition + up * kLookHeight;

  // Terrain between the head and the wanted spot: stand just in front of the first hit.
  float allowed = distance_;
  auto hit = density.raycast(target_, back, distance_ + kCamCollisionMargin);
  occluded_ = hit.has_value();
  if (hit) allowed = std::clamp(hit->distance - kCamCollisionMargin, kCamMinPulledDistance, distance_);
  // Stay under the cloud base (src/planet/world_layout.h): pull in along the same ray.
  const float ceiling = planet::distanceToRadius(target_, back, planet::kCameraCeilingRadius);
  allowed = std::min(allowed, std::max(ceiling, kCamMinPulledDistance));
  if (allowed < actualDistance_) {
    actualDistance_ = allowed; // snap in: never show the inside of a hill
  } else {
    actualDistance_ += (allowed - actualDistance_) * (1.0f - std::exp(-kCamReturnRate * dt));
  }

  position_ = target_ + back * actualDistance_;
  forward_ = -back;
  right_ = glm::normalize(glm::cross(forward_, up));
  up_ = glm::cross(right_, forward_);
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
