// CloudShadowGate: the shadow-shift bound and the rebuild decision.
#include "passes/cloud_shadow_gate.h"

#include <algorithm>
#include <cmath>

namespace terranaut::passes {

void CloudShadowGate::setGeometry(float groundRadius, float topRadius, float windSpeed, float windRadius) {
  const glm::vec4 g(groundRadius, topRadius, windSpeed, windRadius);
  if (g == geometry_)
    return;
  geometry_ = g;
  reach_ = std::sqrt(std::max(topRadius * topRadius - groundRadius * groundRadius, 0.0f));
  windRate_ = windRadius > 0.0f ? std::abs(windSpeed) * topRadius / windRadius : 0.0f;
  valid_ = false;
}

float CloudShadowGate::shift(const CloudShadowGateInputs& built, const CloudShadowGateInputs& now) const {
  const glm::vec3 a = glm::normalize(built.towardSun), b = glm::normalize(now.towardSun);
  const float angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
  return reach_ * angle + windRate_ * std::abs(now.time - built.time);
}

bool CloudShadowGate::update(const CloudShadowGateInputs& now, float maxShift) {
  if (valid_ && shift(built_, now) <= maxShift)
    return false;
  built_ = now;
  valid_ = true;
  ++builds_;
  return true;
}

} // namespace terranaut::passes
