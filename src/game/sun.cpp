// Player-pinned sun direction and the 0.02 rad IBL re-bake gate (spec §8).
#include "game/sun.h"

#include <cmath>

namespace terranaut::game {

glm::vec3 towardSun(glm::vec3 up) {
  glm::vec3 tangentX = glm::vec3(1, 0, 0) - up.x * up;
  if (glm::length(tangentX) < kTangentDegenerate)
    tangentX = glm::vec3(0, 0, 1) - up.z * up;
  return glm::normalize(up * std::cos(kSunTilt) + glm::normalize(tangentX) * std::sin(kSunTilt));
}

float angleBetween(glm::vec3 a, glm::vec3 b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

bool IblBakeGate::update(glm::vec3 dir) {
  if (bakes_ > 0 && angleBetween(dir, last_) <= kIblBakeAngle)
    return false;
  last_ = dir;
  ++bakes_;
  return true;
}

} // namespace terranaut::game
