// Framing measures: capsule proxy coverage by ray casting a coarse pixel grid, and the fade curve.
#include "game/framing.h"

#include <algorithm>
#include <cmath>

namespace terranaut::game {

float astronautFadeForDistance(float d) {
  const float t = std::clamp((kFadeStart - d) / (kFadeStart - kFadeEnd), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

AstronautProxy astronautProxy(glm::vec3 foot, glm::vec3 up) {
  AstronautProxy p;
  const glm::vec3 u = glm::normalize(up);
  p.a = foot + u * p.radius;
  p.b = foot + u * (1.8f - p.radius);
  return p;
}

float distanceToProxy(glm::vec3 point, const AstronautProxy& c) {
  const glm::vec3 ab = c.b - c.a;
  const float t = std::clamp(glm::dot(point - c.a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
  return glm::length(point - (c.a + ab * t)) - c.radius;
}

namespace {

// Ray (origin o, unit dir d) against the capsule, as the union of spheres spaced at most half a
// radius apart along its axis (the sweep between them differs from the true capsule by < 4% of r).
bool hitsCapsule(glm::vec3 o, glm::vec3 d, const AstronautProxy& c) {
  const float len = glm::length(c.b - c.a);
  const int n = std::max(2, static_cast<int>(std::ceil(len / (0.5f * c.radius))) + 1);
  for (int i = 0; i < n; ++i) {
    const glm::vec3 centre = c.a + (c.b - c.a) * (static_cast<float>(i) / static_cast<float>(n - 1));
    const glm::vec3 oc = centre - o;
    const float t = glm::dot(oc, d);
    if (t <= 0.0f && glm::dot(oc, oc) > c.radius * c.radius)
      continue; // behind the eye
    const float dist2 = glm::dot(oc, oc) - t * t;
    if (dist2 <= c.radius * c.radius)
      return true;
  }
  return false;
}

} // namespace

float screenCoverage(const ViewRays& v, const AstronautProxy& proxy, int cols, int rows) {
  if (cols <= 0 || rows <= 0)
    return 0.0f;
  const float th = std::tan(0.5f * v.fovY);
  int hits = 0;
  for (int y = 0; y < rows; ++y) {
    const float ny = 1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(rows);
    for (int x = 0; x < cols; ++x) {
      const float nx = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(cols) - 1.0f;
      const glm::vec3 d = glm::normalize(v.forward + v.right * (nx * th * v.aspect) + v.up * (ny * th));
      if (hitsCapsule(v.position, d, proxy))
        ++hits;
    }
  }
  return static_cast<float>(hits) / static_cast<float>(cols * rows);
}

} // namespace terranaut::game
