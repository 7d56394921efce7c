// Cascaded-shadow-map maths as plain functions (no GL): practical split scheme, one bounding sphere
// per cascade slice (rotation-invariant size) and texel snapping of the light-space origin, so the
// shadow edges do not crawl when the camera turns or moves.
#pragma once
#include <glm/glm.hpp>

#include <array>

namespace terranaut::passes {

inline constexpr int kCascadeCount = 4;

struct CascadeParams {
  float shadowDistance = 120.0f;
  float lambda = 0.75f;       // 0 = uniform splits, 1 = logarithmic
  int resolution = 1024;      // texels per side of a cascade layer
  float casterMargin = 80.0f; // extra depth toward the sun so off-slice casters (the planet) still cast
  int count = kCascadeCount;  // active cascades (quality presets): the same distance in fewer slices
  // > 0: every shadow caster and receiver lies within this radius of the world origin (the planet's
  // bound). A cascade whose slice sphere is larger uses this sphere instead: it covers all the
  // geometry with smaller texels, and a fixed world box does not move with the camera at all.
  float worldRadius = 0.0f;
};

struct CascadeCamera {
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovY = 1.0f;
  float aspect = 1.0f;
  float nearPlane = 0.1f;
};

struct Cascade {
  glm::mat4 viewProj{1.0f}; // world -> light clip ([0,1] depth, conventional: near 0, far 1)
  float splitNear = 0.0f;   // view-space distance along forward where the slice begins
  float splitFar = 0.0f;
  glm::vec3 sphereCenter{0.0f};
  float sphereRadius = 0.0f;
  float texelWorld = 0.0f; // world size of one shadow texel
};

// Split distances (far end of each cascade) by the practical scheme over `count` slices; entries
// past count are 0 (the shaders' cascade lookup then never picks them).
std::array<float, kCascadeCount> cascadeSplits(float nearPlane, float shadowDistance, float lambda,
                                               int count = kCascadeCount);

// towardSun: unit vector toward the sun (light travels along -towardSun).
std::array<Cascade, kCascadeCount> computeCascades(const CascadeCamera& cam, glm::vec3 towardSun,
                                                   const CascadeParams& params);

// std140 mirror of the ShadowBlock in glsl/shadow/cascades.glsl (binding 1).
struct alignas(16) ShadowUniforms {
  glm::mat4 cascadeViewProj[kCascadeCount];
  glm::vec4 splitFar;   // far distance of each cascade (view-space, along the camera forward)
  glm::vec4 texelWorld; // world size of one texel per cascade
  glm::vec4 params; // x = resolution, y = blend band (fraction of a cascade), z = enabled, w = cascade count
  glm::vec4 towardSun;
};
static_assert(sizeof(ShadowUniforms) == 4 * 64 + 4 * 16, "ShadowUniforms must match the std140 block");

ShadowUniforms packShadowUniforms(const std::array<Cascade, kCascadeCount>& cascades, glm::vec3 towardSun,
                                  int resolution, bool enabled, int count = kCascadeCount);

} // namespace terranaut::passes
