// C++ mirror of glsl/lib/slots.glsl: every texture unit, image unit and buffer binding the render
// passes use, by name. tests/passes/slots_test.cpp compares each constant with its GLSL #define, and
// tools/check-slots.sh fails on a literal unit in src/passes/, so a slot is written once per side.
#pragma once
#include "gl/gl.h"

namespace terranaut::passes::slots {

// Uniform blocks.
inline constexpr GLuint kViewBlock = 0;       // VIEW_BLOCK, lib/view_uniforms.glsl
inline constexpr GLuint kShadowBlock = 1;     // SHADOW_BLOCK, shadow/cascades.glsl
inline constexpr GLuint kAtmosphereBlock = 2; // ATMOSPHERE_BLOCK, lib/atmosphere.glsl
inline constexpr GLuint kCloudBlock = 3;      // CLOUD_BLOCK, clouds/cloud_layout.glsl
inline constexpr GLuint kPassBlock = 4;       // PASS_BLOCK: the running pass's own parameters
inline constexpr GLuint kGizmoBlock = 5;      // GIZMO_BLOCK: BrushGizmoParams

inline constexpr GLuint kOutImage = 0; // OUT_IMAGE

// G-buffer and the lit passes' shared inputs.
inline constexpr GLuint kAlbedo = 0;    // GBUFFER_ALBEDO_UNIT
inline constexpr GLuint kNormal = 1;    // GBUFFER_NORMAL_UNIT
inline constexpr GLuint kMaterial = 2;  // GBUFFER_MATERIAL_UNIT
inline constexpr GLuint kDepth = 3;     // GBUFFER_DEPTH_UNIT
inline constexpr GLuint kMotion = 4;    // GBUFFER_MOTION_UNIT
inline constexpr GLuint kAo = 5;        // AO_UNIT
inline constexpr GLuint kShadowMap = 6; // SHADOW_MAP_UNIT

// Deferred lighting.
inline constexpr GLuint kIrradiance = 7;               // LIGHTING_IRRADIANCE_UNIT
inline constexpr GLuint kPrefiltered = 8;              // LIGHTING_PREFILTERED_UNIT
inline constexpr GLuint kBrdfLut = 9;                  // LIGHTING_BRDF_LUT_UNIT
inline constexpr GLuint kCloudShadow = 10;             // CLOUD_SHADOW_UNIT
inline constexpr GLuint kAerialInScatter = 11;         // LIGHTING_AERIAL_INSCATTER_UNIT
inline constexpr GLuint kAerialTransmittance = 12;     // LIGHTING_AERIAL_TRANSMITTANCE_UNIT
inline constexpr GLuint kAerialInScatterImage = 0;     // AERIAL_INSCATTER_IMAGE
inline constexpr GLuint kAerialTransmittanceImage = 1; // AERIAL_TRANSMITTANCE_IMAGE

// The merged shading pass (low preset).
inline constexpr GLuint kShadingTransmittanceLut = 14; // SHADING_TRANSMITTANCE_UNIT
inline constexpr GLuint kShadingMultiScatLut = 15;     // SHADING_MULTISCAT_UNIT
inline constexpr GLuint kShadingSkyViewLut = 16;       // SHADING_SKY_VIEW_UNIT
inline constexpr GLuint kShadingLitImage = 1;          // SHADING_LIT_IMAGE

// Tile lists (src/passes/tile_classify.h).
inline constexpr GLuint kTileSkyBuffer = 0;      // TILE_SKY_BUFFER
inline constexpr GLuint kTileGeometryBuffer = 1; // TILE_GEOMETRY_BUFFER
inline constexpr GLuint kTileListBuffer = 0;     // TILE_LIST_BUFFER
inline constexpr GLuint kTileCloudBuffer = 2;    // TILE_CLOUD_BUFFER

// Debug views.
inline constexpr GLuint kDebugHdr = 7; // DEBUG_HDR_UNIT
inline constexpr GLuint kDebugSky = 8; // DEBUG_SKY_UNIT

// Atmosphere LUTs and the IBL bake.
inline constexpr GLuint kTransmittanceLut = 0; // ATMOSPHERE_TRANSMITTANCE_UNIT
inline constexpr GLuint kMultiScatLut = 1;     // ATMOSPHERE_MULTISCAT_UNIT
inline constexpr GLuint kSkyViewLut = 2;       // ATMOSPHERE_SKY_VIEW_UNIT
inline constexpr GLuint kPanorama = 0;         // SKY_PANORAMA_UNIT
inline constexpr GLuint kShBuffer = 0;         // SKY_SH_BUFFER

// Clouds (the march reads depth at kDepth).
inline constexpr GLuint kCloudBaseNoise = 11;        // CLOUD_BASE_NOISE_UNIT
inline constexpr GLuint kCloudDetailNoise = 12;      // CLOUD_DETAIL_NOISE_UNIT
inline constexpr GLuint kCloudOverlay = 13;          // CLOUD_OVERLAY_UNIT
inline constexpr GLuint kCloudHistory = 14;          // CLOUD_HISTORY_UNIT
inline constexpr GLuint kCloudHistoryAux = 15;       // CLOUD_HISTORY_AUX_UNIT
inline constexpr GLuint kCloudAuxImage = 1;          // CLOUD_AUX_IMAGE
inline constexpr GLuint kCloudProbeBuffer = 0;       // CLOUD_PROBE_BUFFER
inline constexpr GLuint kCloudProbeResultBuffer = 1; // CLOUD_PROBE_RESULT_BUFFER

inline constexpr GLuint kGtaoHalf = 0; // GTAO_HALF_UNIT

inline constexpr GLuint kTaaCurrent = 0; // TAA_CURRENT_UNIT
inline constexpr GLuint kTaaHistory = 1; // TAA_HISTORY_UNIT

inline constexpr GLuint kBloomSource = 0; // BLOOM_SOURCE_UNIT
inline constexpr GLuint kBloomChain = 1;  // BLOOM_CHAIN_UNIT

inline constexpr GLuint kHdr = 0;               // HDR_UNIT
inline constexpr GLuint kExposureState = 0;     // EXPOSURE_STATE_BUFFER
inline constexpr GLuint kExposureHistogram = 1; // EXPOSURE_HISTOGRAM_BUFFER

inline constexpr GLuint kPattern = 0;         // PATTERN_UNIT
inline constexpr GLuint kPatternTriangle = 1; // PATTERN_TRIANGLE_UNIT

} // namespace terranaut::passes::slots
