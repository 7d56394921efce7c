// std140 mirrors of the per-pass parameter blocks (binding slots::kPassBlock) of the TAA resolve,
// the debug views, the exposure adaptation and the bloom chain; each names its GLSL block.
// tests/passes/slots_test.cpp checks the offsets against the driver's (LightingParams lives in
// src/passes/lighting_pass.h).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>

namespace terranaut::passes {

// TaaParams, glsl/post/taa.comp.glsl.
struct TaaParams {
  std::int32_t historyValid = 0;
  float blend = 0.0f; // weight of the current frame
  float gamma = 0.0f; // variance box half-size in standard deviations
  std::int32_t clip = 1;
};
static_assert(sizeof(TaaParams) == 16 && offsetof(TaaParams, gamma) == 8 && offsetof(TaaParams, clip) == 12);

// DebugViewParams, glsl/debug/debug_view.comp.glsl.
struct DebugViewParams {
  std::int32_t view = 0; // passes::DebugView
  std::int32_t hasSky = 0;
  float litExposure = 1.0f;
  float pad0 = 0.0f;
  glm::vec3 skyColor{0.0f}; // shown by `sky` when no sky pass ran
  float pad1 = 0.0f;
};
static_assert(sizeof(DebugViewParams) == 32 && offsetof(DebugViewParams, litExposure) == 8 &&
              offsetof(DebugViewParams, skyColor) == 16);

// AdaptParams, glsl/exposure/adapt.comp.glsl.
struct AdaptParams {
  float lowPercentile = 0.0f;
  float highPercentile = 1.0f;
  float key = 0.18f;
  float minExposure = 0.0f;
  float maxExposure = 1.0f;
  float alpha = 1.0f; // 1 - exp(-dt / tau)
  std::int32_t autoExposure = 1;
  float fixedExposure = 1.0f;
};
static_assert(sizeof(AdaptParams) == 32 && offsetof(AdaptParams, alpha) == 20 &&
              offsetof(AdaptParams, autoExposure) == 24 && offsetof(AdaptParams, fixedExposure) == 28);

// BloomDownParams / BloomUpParams / BloomMixParams, glsl/post/bloom_{down,up,mix}.comp.glsl. The
// down and up chains upload one per level (the level's LODs).
struct BloomDownParams {
  float srcLod = 0.0f;
  std::int32_t karis = 0;
  float pad[2]{};
};
static_assert(sizeof(BloomDownParams) == 16 && offsetof(BloomDownParams, karis) == 4);
struct BloomUpParams {
  float lowLod = 0.0f;
  float baseLod = 0.0f;
  std::int32_t hasBase = 1; // 0: output the tent only
  float pad = 0.0f;
};
static_assert(sizeof(BloomUpParams) == 16 && offsetof(BloomUpParams, hasBase) == 8);
struct BloomMixParams {
  float intensity = 0.0f;
  float invLevels = 1.0f;
  float pad[2]{};
};
static_assert(sizeof(BloomMixParams) == 16 && offsetof(BloomMixParams, invLevels) == 4);

} // namespace terranaut::passes
