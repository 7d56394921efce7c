// C++ mirror of glsl/astronaut/skin_layout.glsl: SSBO bindings and the skinned vertex record
// (tests/astronaut/astronaut_slots_test.cpp checks the bindings against the linked shaders).
#pragma once
#include <cstddef>

#include <glm/glm.hpp>

namespace terranaut::astronaut::gpu {

struct SkinnedVertex {
  glm::vec4 position; // world space, w = 1
  glm::vec4 normal;   // world space, unit, w = 0
};
static_assert(sizeof(SkinnedVertex) == 32 && offsetof(SkinnedVertex, normal) == 16, "std430 SkinnedVertex");

enum SkinBinding : unsigned {
  kBindPositions = 0,
  kBindNormals = 1,
  kJoints = 2,
  kWeights = 3,
  kPaletteBase = 4,
  kPalette = 5,
  kSkinned = 6,
  kPrevSkinned = 7,
  kUvs = 8,
};

// Texture unit of uBaseColorTex in glsl/astronaut/astronaut.frag.glsl (`layout(binding = 0)`).
// tests/astronaut/astronaut_slots_test.cpp asks the driver for it and for every SkinBinding above.
inline constexpr unsigned kBaseColorUnit = 0;

} // namespace terranaut::astronaut::gpu
