// CPU twin of the cloud shell traversal (glsl/clouds/shell.glsl) and the noise/wind frame.
#include "passes/clouds_shell.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace terranaut::passes {

namespace {
// Entry/exit of a sphere at the origin; x > y when missed.
glm::vec2 sphereRange(glm::vec3 ro, glm::vec3 rd, float r) {
  const float b = glm::dot(ro, rd);
  const float c = glm::dot(ro, ro) - r * r;
  const float disc = b * b - c;
  if (disc < 0.0f)
    return {1.0f, -1.0f};
  const float q = std::sqrt(disc);
  return {-b - q, -b + q};
}
} // namespace

ShellRange shellRange(glm::vec3 ro, glm::vec3 rd, float rInner, float rOuter) {
  const float r = glm::length(ro);
  const glm::vec2 inner = sphereRange(ro, rd, rInner);
  const glm::vec2 outer = sphereRange(ro, rd, rOuter);
  const bool innerAhead = inner.x <= inner.y && inner.x > 0.0f;
  if (r < rInner)
    return {inner.y, outer.y};
  if (r <= rOuter)
    return {0.0f, innerAhead ? std::min(inner.x, outer.y) : outer.y};
  if (outer.x > outer.y || outer.x < 0.0f)
    return {};
  return {outer.x, innerAhead ? inner.x : outer.y};
}

int cloudStepCount(float span, float thickness, int minSteps, int maxSteps) {
  const float n = std::ceil(span / (thickness * 0.4f));
  return static_cast<int>(std::clamp(n, static_cast<float>(minSteps), static_cast<float>(maxSteps)));
}

glm::mat3 cloudNoiseFrame(float time, float windSpeed, float windRadius) {
  // Generic axis and angle: the lattice of the tiling noise textures is tilted against every world axis.
  const glm::quat fixed = glm::angleAxis(1.1f, glm::normalize(glm::vec3(1.0f, 2.0f, 3.0f)));
  // The field moves forward by the wind rotation W, so a sample at p reads the field at W^-1 p.
  const float angle = windRadius > 0.0f ? windSpeed * time / windRadius : 0.0f;
  const glm::quat wind = glm::angleAxis(angle, glm::normalize(kCloudWindAxis));
  return glm::mat3_cast(fixed * glm::inverse(wind));
}

CloudShadowFrame cloudShadowFrame(glm::vec3 towardSun, float extent, float planeDistance) {
  const glm::vec3 s = glm::normalize(towardSun);
  // The world axis least aligned with the sun: the basis never degenerates. Its switch rotates the
  // square, which is harmless: the lighting looks the map up through the frame it was built with.
  const glm::vec3 a = glm::abs(s);
  const glm::vec3 ref = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0)
                        : a.y <= a.z             ? glm::vec3(0, 1, 0)
                                                 : glm::vec3(0, 0, 1);
  const glm::vec3 u = glm::normalize(glm::cross(ref, s));
  return {u, glm::cross(s, u), s, extent, planeDistance};
}

float cloudShadowTransmittance(const CloudShadowTexel& t, const CloudShadowFrame& f, glm::vec3 p) {
  const float od = std::clamp(t.meanExtinction * (t.front - glm::dot(p, f.s)), 0.0f, t.opticalDepth);
  return std::exp(-od);
}

} // namespace terranaut::passes
