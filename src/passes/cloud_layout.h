// C++ mirror of glsl/clouds/cloud_layout.glsl: the cloud parameter block (std140). Its binding and the
// cloud texture units are in src/passes/slots.h.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>

namespace terranaut::passes {

struct alignas(16) CloudUniforms {
  glm::mat4 noiseFrame; // upper 3x3 used
  glm::vec4 shell;      // inner radius, outer radius, coverage, extinction
  glm::vec4 noise;      // base frequency, detail frequency, detail erosion, light march length
  glm::vec4 fade;       // camera fade start, end, shadow extinction scale, unused
  glm::vec4 ambient;    // rgb, unused
  glm::ivec4 steps;     // min, max, stride, shadow steps
  glm::vec4 shadowU;    // xyz axis, w = 1 / (2 extent) (0 = no map)
  glm::vec4 shadowV;
  glm::vec4 shadowS; // xyz toward the sun, w = plane distance
};
static_assert(sizeof(CloudUniforms) == 64 + 8 * 16);
static_assert(offsetof(CloudUniforms, shell) == 64);
static_assert(offsetof(CloudUniforms, noise) == 80);
static_assert(offsetof(CloudUniforms, fade) == 96);
static_assert(offsetof(CloudUniforms, ambient) == 112);
static_assert(offsetof(CloudUniforms, steps) == 128);
static_assert(offsetof(CloudUniforms, shadowU) == 144);
static_assert(offsetof(CloudUniforms, shadowV) == 160);
static_assert(offsetof(CloudUniforms, shadowS) == 176);

} // namespace terranaut::passes
