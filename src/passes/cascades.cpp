// Cascade splits, bounding spheres and texel-snapped light matrices.
#include "passes/cascades.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace terranaut::passes {

std::array<float, kCascadeCount> cascadeSplits(float nearPlane, float shadowDistance, float lambda,
                                               int count) {
  std::array<float, kCascadeCount> s{};
  count = std::clamp(count, 1, kCascadeCount);
  for (int i = 0; i < count; ++i) {
    const float f = static_cast<float>(i + 1) / static_cast<float>(count);
    const float logSplit = nearPlane * std::pow(shadowDistance / nearPlane, f);
    const float uniSplit = nearPlane + (shadowDistance - nearPlane) * f;
    s[static_cast<std::size_t>(i)] = lambda * logSplit + (1.0f - lambda) * uniSplit;
  }
  return s;
}

std::array<Cascade, kCascadeCount> computeCascades(const CascadeCamera& cam, glm::vec3 towardSun,
                                                   const CascadeParams& params) {
  const int count = std::clamp(params.count, 1, kCascadeCount);
  const auto splits = cascadeSplits(cam.nearPlane, params.shadowDistance, params.lambda, count);
  const glm::vec3 f = glm::normalize(cam.forward);
  const glm::vec3 r = glm::normalize(glm::cross(f, cam.up));
  const glm::vec3 u = glm::cross(r, f);
  const float ty = std::tan(cam.fovY * 0.5f);
  const float tx = ty * cam.aspect;
  const glm::vec3 l = glm::normalize(towardSun);
  // Any fixed reference not parallel to the light: the light basis must not depend on the camera.
  const glm::vec3 ref = std::abs(l.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);

  std::array<Cascade, kCascadeCount> out{};
  float prev = cam.nearPlane;
  for (int i = 0; i < count; ++i) { // inactive cascades stay default (splitFar 0: never selected)
    Cascade& c = out[static_cast<std::size_t>(i)];
    c.splitNear = prev;
    c.splitFar = splits[static_cast<std::size_t>(i)];
    prev = c.splitFar;
    // The centroid of the slice's 8 corners sits on the view axis at a fixed distance, and the
    // radius is the farthest corner: both depend only on the split distances, so turning the camera
    // never changes the cascade's size (no shimmering from scale changes).
    const float dMid = 0.5f * (c.splitNear + c.splitFar);
    const glm::vec3 centre = cam.position + f * dMid;
    float radius = 0.0f;
    for (float d : {c.splitNear, c.splitFar})
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f}) {
          const glm::vec3 corner = cam.position + f * d + r * (sx * tx * d) + u * (sy * ty * d);
          radius = std::max(radius, glm::length(corner - centre));
        }
    radius = std::ceil(radius * 16.0f) / 16.0f;
    // The slice's sphere can hold far more than the world (the far slices of a small planet): the
    // world's own sphere then bounds every receiver the slice can see, whatever the camera does.
    glm::vec3 boxCentre = centre;
    if (params.worldRadius > 0.0f && params.worldRadius < radius) {
      boxCentre = glm::vec3(0.0f);
      radius = params.worldRadius;
    }

    const float back = radius + params.casterMargin;
    const glm::mat4 view = glm::lookAt(boxCentre + l * back, boxCentre, ref);
    glm::mat4 proj = glm::ortho(-radius, radius, -radius, radius, 0.0f, back + radius);
    glm::mat4 vp = proj * view;
    // Snap the light-space origin to whole texels: a world point then always lands on the same
    // texel position, so moving the camera translates the shadow map by whole texels only.
    const float half = static_cast<float>(params.resolution) * 0.5f;
    glm::vec4 origin = vp * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::vec2 o = glm::vec2(origin) * half;
    const glm::vec2 snapped = glm::round(o);
    proj[3][0] += (snapped.x - o.x) / half;
    proj[3][1] += (snapped.y - o.y) / half;
    c.viewProj = proj * view;
    c.sphereCenter = boxCentre;
    c.sphereRadius = radius;
    c.texelWorld = 2.0f * radius / static_cast<float>(params.resolution);
  }
  return out;
}

ShadowUniforms packShadowUniforms(const std::array<Cascade, kCascadeCount>& cascades, glm::vec3 towardSun,
                                  int resolution, bool enabled, int count) {
  ShadowUniforms u{};
  for (int i = 0; i < kCascadeCount; ++i) {
    const Cascade& c = cascades[static_cast<std::size_t>(i)];
    u.cascadeViewProj[i] = c.viewProj;
    u.splitFar[i] = c.splitFar;
    u.texelWorld[i] = c.texelWorld;
  }
  u.params = glm::vec4(static_cast<float>(resolution), 0.12f, enabled ? 1.0f : 0.0f,
                       static_cast<float>(std::clamp(count, 1, kCascadeCount)));
  u.towardSun = glm::vec4(glm::normalize(towardSun), 0.0f);
  return u;
}

} // namespace terranaut::passes
