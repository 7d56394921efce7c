// std140 mirrors of the per-pass parameter blocks (binding slots::kPassBlock) of the TAA resolve,
// the debug views, the exposure adaptation, the bloom chain, GTAO, the brush gizmo and the IBL bake;
// each names its GLSL block.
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

// ExposureHistogramParams, glsl/exposure/histogram.comp.glsl.
struct ExposureHistogramParams {
  std::int32_t stride = 1; // MeteringParams::stride
  std::int32_t pad[3]{};
};
static_assert(sizeof(ExposureHistogramParams) == 16 && offsetof(ExposureHistogramParams, stride) == 0);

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

// AerialLutParams, glsl/sky/aerial_lut.comp.glsl.
struct AerialLutParams {
  float maxDist = 1.0f; // distance of the last slice
  float pad[3]{};
};
static_assert(sizeof(AerialLutParams) == 16 && offsetof(AerialLutParams, maxDist) == 0);

// SkyBakeParams, glsl/sky/bake_params.glsl (sky-view bake, panorama, prefilter, BRDF LUT shaders).
struct SkyBakeParams {
  glm::vec3 origin{0.0f};
  float exposure = 1.0f;
  glm::vec3 towardSun{0.0f, 1.0f, 0.0f};
  float roughness = 0.0f;
  std::int32_t samples = 1;
  float pad[3]{};
};
static_assert(sizeof(SkyBakeParams) == 48 && offsetof(SkyBakeParams, exposure) == 12 &&
              offsetof(SkyBakeParams, towardSun) == 16 && offsetof(SkyBakeParams, roughness) == 28 &&
              offsetof(SkyBakeParams, samples) == 32);

// GtaoHorizonParams, glsl/gtao/horizon.comp.glsl.
struct GtaoHorizonParams {
  std::int32_t slices = 1;
  std::int32_t steps = 1;  // per side
  float radius = 1.0f;     // world units
  float falloffMul = 0.0f; // weight = saturate(dist * mul + add)
  float falloffAdd = 1.0f;
  float maxRadiusPx = 1.0f; // full-res pixels
  float power = 1.0f;
  std::int32_t frameNoise = 0; // added to the noise index
};
static_assert(sizeof(GtaoHorizonParams) == 32 && offsetof(GtaoHorizonParams, falloffAdd) == 16 &&
              offsetof(GtaoHorizonParams, frameNoise) == 28);
// GtaoFilterParams, glsl/gtao/gtao_common.glsl (the denoise and upsample shaders).
struct GtaoFilterParams {
  float depthTolerance = 0.1f; // relative view-distance difference that gets zero weight
  float pad[3]{};
};
static_assert(sizeof(GtaoFilterParams) == 16);

// BrushGizmoParams, glsl/gizmo/brush.comp.glsl. mat3 in std140 is three vec4-strided columns.
struct BrushGizmoParams {
  glm::vec4 sphere{0.0f}; // xyz centre, w radius
  glm::vec3 color{1.0f};
  float alpha = 0.3f;
  glm::vec4 shapeFrame[3]{}; // columns right, up, forward (xyz)
  std::int32_t shape = 0;    // 0 sphere, 1 cube, 2 cylinder
  float shapeHalf = 0.0f;
  std::int32_t planeOn = 0;
  float pad0 = 0.0f;
  glm::vec4 plane{0.0f}; // xyz unit normal, w = dot(normal, point on the plane)
  glm::vec3 planeColor{0.0f};
  float pad1 = 0.0f;
  glm::ivec2 origin{0}; // the dispatch's screen-rectangle corner
  std::int32_t pad2[2]{};
};
static_assert(sizeof(BrushGizmoParams) == 144 && offsetof(BrushGizmoParams, alpha) == 28 &&
              offsetof(BrushGizmoParams, shapeFrame) == 32 && offsetof(BrushGizmoParams, shape) == 80 &&
              offsetof(BrushGizmoParams, planeOn) == 88 && offsetof(BrushGizmoParams, plane) == 96 &&
              offsetof(BrushGizmoParams, planeColor) == 112 && offsetof(BrushGizmoParams, origin) == 128);

} // namespace terranaut::passes
