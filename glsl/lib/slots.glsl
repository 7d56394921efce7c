// Every binding slot the render passes use, named once. C++ mirror: src/passes/slots.h;
// tests/passes/slots_test.cpp checks that every #define here has the same value there, and
// tools/check-slots.sh fails on a literal unit in src/passes/ or in a pass shader's layout line.
// Units are per shader invocation: two passes may give one number two names, one pass may not.
#ifndef LIB_SLOTS_GLSL
#define LIB_SLOTS_GLSL

// Uniform blocks (the renderer binds the view, shadow and atmosphere blocks once per frame).
#define VIEW_BLOCK 0       // ViewBlock, lib/view_uniforms.glsl
#define SHADOW_BLOCK 1     // ShadowBlock, shadow/cascades.glsl
#define ATMOSPHERE_BLOCK 2 // AtmosphereBlock, lib/atmosphere.glsl
#define CLOUD_BLOCK 3      // CloudBlock, clouds/cloud_layout.glsl
#define PASS_BLOCK 4       // the running pass's own std140 parameter block
#define GIZMO_BLOCK 5      // BrushGizmoParams, gizmo/brush_gizmo.glsl (own pass or merged shading)

// The image a full-screen compute pass writes (or reads and writes).
#define OUT_IMAGE 0

// G-buffer and what the lit passes read beside it (deferred lighting, debug views, TAA, GTAO, sky).
#define GBUFFER_ALBEDO_UNIT 0
#define GBUFFER_NORMAL_UNIT 1
#define GBUFFER_MATERIAL_UNIT 2
#define GBUFFER_DEPTH_UNIT 3 // reverse-Z
#define GBUFFER_MOTION_UNIT 4
#define AO_UNIT 5
#define SHADOW_MAP_UNIT 6

// Deferred lighting (lighting/deferred.comp.glsl).
#define LIGHTING_IRRADIANCE_UNIT 7
#define LIGHTING_PREFILTERED_UNIT 8
#define LIGHTING_BRDF_LUT_UNIT 9
#define CLOUD_SHADOW_UNIT 10 // clouds/shadow_sample.glsl
// The low preset's froxel aerial perspective (sky/aerial_lut.comp.glsl writes it, the lighting reads it).
#define LIGHTING_AERIAL_INSCATTER_UNIT 11
#define LIGHTING_AERIAL_TRANSMITTANCE_UNIT 12
#define AERIAL_INSCATTER_IMAGE 0
#define AERIAL_TRANSMITTANCE_IMAGE 1
// The low preset's merged shading pass (lighting/shading.comp.glsl): sky + lighting + gizmo + cloud
// composite in one dispatch. It reads the G-buffer on units 0..2, so its atmosphere LUTs sit above
// everything else it samples (the cloud overlay is CLOUD_OVERLAY_UNIT); the lit HDR (before gizmo and
// clouds, what the exposure meters) is its second image.
#define SHADING_TRANSMITTANCE_UNIT 14
#define SHADING_MULTISCAT_UNIT 15
#define SHADING_SKY_VIEW_UNIT 16
#define SHADING_LIT_IMAGE 1

// Tile lists (tiles/*.glsl, src/passes/tile_classify.h): TileClassify writes the sky and geometry
// lists; the sky and the deferred lighting each read their own list (and dispatch over it) at
// TILE_LIST_BUFFER. Clouds.tiles (tiles/classify_overlay.comp.glsl) writes the cloud list at
// TILE_CLOUD_BUFFER, which the cloud composite reads at TILE_LIST_BUFFER.
#define TILE_SKY_BUFFER 0
#define TILE_GEOMETRY_BUFFER 1
#define TILE_LIST_BUFFER 0
#define TILE_CLOUD_BUFFER 2

// Debug views (debug/debug_view.comp.glsl).
#define DEBUG_HDR_UNIT 7
#define DEBUG_SKY_UNIT 8

// Atmosphere LUTs (lib/atmosphere.glsl) and the sky's IBL bake (sky/*.comp.glsl).
#define ATMOSPHERE_TRANSMITTANCE_UNIT 0
#define ATMOSPHERE_MULTISCAT_UNIT 1
#define ATMOSPHERE_SKY_VIEW_UNIT 2
#define SKY_PANORAMA_UNIT 0
#define SKY_SH_BUFFER 0

// Clouds (clouds/*.comp.glsl): above the G-buffer's units, which lib/gbuffer.glsl declares in the
// same shaders (two sampler types on one unit is an error where both are active).
#define CLOUD_BASE_NOISE_UNIT 11
#define CLOUD_DETAIL_NOISE_UNIT 12
#define CLOUD_OVERLAY_UNIT 13
// The temporal march (clouds/temporal.glsl): last frame's overlay and distances, this frame's distances.
#define CLOUD_HISTORY_UNIT 14
#define CLOUD_HISTORY_AUX_UNIT 15
#define CLOUD_AUX_IMAGE 1
#define CLOUD_PROBE_BUFFER 0        // shell_probe.comp.glsl (tests/passes/clouds_shell_test.cpp)
#define CLOUD_PROBE_RESULT_BUFFER 1

// GTAO (gtao/*.comp.glsl): the raw half-resolution term the denoise and the upsample read.
#define GTAO_HALF_UNIT 0

// TAA (post/taa.comp.glsl); motion and depth are the G-buffer's.
#define TAA_CURRENT_UNIT 0
#define TAA_HISTORY_UNIT 1

// Bloom (post/bloom_*.comp.glsl): the source of a down or up step (the HDR or the coarser level),
// and the chain the up steps add and the mix reads (the mix's HDR is HDR_UNIT).
#define BLOOM_SOURCE_UNIT 0
#define BLOOM_CHAIN_UNIT 1

// Exposure and composite (exposure/*.comp.glsl, composite/composite.comp.glsl).
#define HDR_UNIT 0
#define EXPOSURE_STATE_BUFFER 0
#define EXPOSURE_HISTOGRAM_BUFFER 1

// Foundation pattern scene (pattern/*.comp.glsl).
#define PATTERN_UNIT 0
#define PATTERN_TRIANGLE_UNIT 1
#endif
