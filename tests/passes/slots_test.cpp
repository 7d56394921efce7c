// Binding slots named once: every #define of glsl/lib/slots.glsl equals its C++ mirror in
// src/passes/slots.h (and no slot is missing on either side of the table), the driver reports the
// named units for the shaders' samplers, and every per-pass std140 block matches its C++ mirror
// (lighting, merged shading, TAA, debug view, exposure, bloom, GTAO, brush gizmo, IBL bake).
#include "common/gl_test_context.h"
#include "common/test_paths.h"
#include "gl/debug_output.h"
#include "gl/program.h"
#include "passes/lighting_pass.h"
#include "passes/pass_params.h"
#include "passes/slots.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <fstream>
#include <initializer_list>
#include <map>
#include <regex>
#include <string>

namespace terranaut::testing {
namespace {
namespace slots = passes::slots;

std::map<std::string, unsigned> glslDefines(const char* file) {
  std::ifstream f(sourceDir() / "glsl" / file);
  EXPECT_TRUE(f) << file;
  const std::regex line(R"(^\s*#define\s+(\w+)\s+(\d+)\b)");
  std::map<std::string, unsigned> out;
  for (std::string s; std::getline(f, s);) {
    std::smatch m;
    if (std::regex_search(s, m, line))
      out[m[1]] = static_cast<unsigned>(std::stoul(m[2]));
  }
  return out;
}

TEST(Slots, GlslDefinesMatchTheCppMirror) {
  const std::map<std::string, unsigned> mirror = {
      {"VIEW_BLOCK", slots::kViewBlock},
      {"SHADOW_BLOCK", slots::kShadowBlock},
      {"ATMOSPHERE_BLOCK", slots::kAtmosphereBlock},
      {"CLOUD_BLOCK", slots::kCloudBlock},
      {"PASS_BLOCK", slots::kPassBlock},
      {"GIZMO_BLOCK", slots::kGizmoBlock},
      {"OUT_IMAGE", slots::kOutImage},
      {"GBUFFER_ALBEDO_UNIT", slots::kAlbedo},
      {"GBUFFER_NORMAL_UNIT", slots::kNormal},
      {"GBUFFER_MATERIAL_UNIT", slots::kMaterial},
      {"GBUFFER_DEPTH_UNIT", slots::kDepth},
      {"GBUFFER_MOTION_UNIT", slots::kMotion},
      {"AO_UNIT", slots::kAo},
      {"SHADOW_MAP_UNIT", slots::kShadowMap},
      {"LIGHTING_IRRADIANCE_UNIT", slots::kIrradiance},
      {"TILE_SKY_BUFFER", slots::kTileSkyBuffer},
      {"TILE_GEOMETRY_BUFFER", slots::kTileGeometryBuffer},
      {"TILE_LIST_BUFFER", slots::kTileListBuffer},
      {"TILE_CLOUD_BUFFER", slots::kTileCloudBuffer},
      {"LIGHTING_PREFILTERED_UNIT", slots::kPrefiltered},
      {"LIGHTING_BRDF_LUT_UNIT", slots::kBrdfLut},
      {"CLOUD_SHADOW_UNIT", slots::kCloudShadow},
      {"LIGHTING_AERIAL_INSCATTER_UNIT", slots::kAerialInScatter},
      {"LIGHTING_AERIAL_TRANSMITTANCE_UNIT", slots::kAerialTransmittance},
      {"AERIAL_INSCATTER_IMAGE", slots::kAerialInScatterImage},
      {"SHADING_TRANSMITTANCE_UNIT", slots::kShadingTransmittanceLut},
      {"SHADING_MULTISCAT_UNIT", slots::kShadingMultiScatLut},
      {"SHADING_SKY_VIEW_UNIT", slots::kShadingSkyViewLut},
      {"SHADING_LIT_IMAGE", slots::kShadingLitImage},
      {"AERIAL_TRANSMITTANCE_IMAGE", slots::kAerialTransmittanceImage},
      {"DEBUG_HDR_UNIT", slots::kDebugHdr},
      {"DEBUG_SKY_UNIT", slots::kDebugSky},
      {"ATMOSPHERE_TRANSMITTANCE_UNIT", slots::kTransmittanceLut},
      {"ATMOSPHERE_MULTISCAT_UNIT", slots::kMultiScatLut},
      {"ATMOSPHERE_SKY_VIEW_UNIT", slots::kSkyViewLut},
      {"SKY_PANORAMA_UNIT", slots::kPanorama},
      {"SKY_SH_BUFFER", slots::kShBuffer},
      {"CLOUD_BASE_NOISE_UNIT", slots::kCloudBaseNoise},
      {"CLOUD_DETAIL_NOISE_UNIT", slots::kCloudDetailNoise},
      {"CLOUD_OVERLAY_UNIT", slots::kCloudOverlay},
      {"CLOUD_HISTORY_UNIT", slots::kCloudHistory},
      {"CLOUD_HISTORY_AUX_UNIT", slots::kCloudHistoryAux},
      {"CLOUD_AUX_IMAGE", slots::kCloudAuxImage},
      {"CLOUD_PROBE_BUFFER", slots::kCloudProbeBuffer},
      {"CLOUD_PROBE_RESULT_BUFFER", slots::kCloudProbeResultBuffer},
      {"GTAO_HALF_UNIT", slots::kGtaoHalf},
      {"TAA_CURRENT_UNIT", slots::kTaaCurrent},
      {"TAA_HISTORY_UNIT", slots::kTaaHistory},
      {"BLOOM_SOURCE_UNIT", slots::kBloomSource},
      {"BLOOM_CHAIN_UNIT", slots::kBloomChain},
      {"HDR_UNIT", slots::kHdr},
      {"EXPOSURE_STATE_BUFFER", slots::kExposureState},
      {"EXPOSURE_HISTOGRAM_BUFFER", slots::kExposureHistogram},
      {"PATTERN_UNIT", slots::kPattern},
      {"PATTERN_TRIANGLE_UNIT", slots::kPatternTriangle},
  };
  EXPECT_EQ(glslDefines("lib/slots.glsl"), mirror);
}

// The unit the linked program gives a sampler uniform (its layout(binding) after the preprocessor).
GLint samplerUnit(const gl::Program& p, const char* name) {
  const GLint loc = glGetUniformLocation(p.id(), name);
  EXPECT_GE(loc, 0) << name;
  GLint unit = -1;
  if (loc >= 0)
    glGetUniformiv(p.id(), loc, &unit);
  return unit;
}

TEST(Slots, ShadersSampleAtTheNamedUnits) {
  REQUIRE_GL();
  const gl::Program lighting = gl::Program::compute(shaderLoader(), "lighting/deferred.comp.glsl");
  EXPECT_EQ(samplerUnit(lighting, "uAlbedo"), GLint(slots::kAlbedo));
  EXPECT_EQ(samplerUnit(lighting, "uNormal"), GLint(slots::kNormal));
  EXPECT_EQ(samplerUnit(lighting, "uMaterial"), GLint(slots::kMaterial));
  EXPECT_EQ(samplerUnit(lighting, "uDepth"), GLint(slots::kDepth));
  EXPECT_EQ(samplerUnit(lighting, "uAo"), GLint(slots::kAo));
  EXPECT_EQ(samplerUnit(lighting, "uShadow"), GLint(slots::kShadowMap));
  EXPECT_EQ(samplerUnit(lighting, "uIrradiance"), GLint(slots::kIrradiance));
  EXPECT_EQ(samplerUnit(lighting, "uPrefiltered"), GLint(slots::kPrefiltered));
  EXPECT_EQ(samplerUnit(lighting, "uBrdfLut"), GLint(slots::kBrdfLut));
  EXPECT_EQ(samplerUnit(lighting, "uCloudShadow"), GLint(slots::kCloudShadow));
  // The merged pass samples the G-buffer, the lighting's maps, the overlay and the LUTs moved above them.
  const gl::Program shading = gl::Program::compute(shaderLoader(), "lighting/shading.comp.glsl");
  EXPECT_EQ(samplerUnit(shading, "uAlbedo"), GLint(slots::kAlbedo));
  EXPECT_EQ(samplerUnit(shading, "uDepth"), GLint(slots::kDepth));
  EXPECT_EQ(samplerUnit(shading, "uShadow"), GLint(slots::kShadowMap));
  EXPECT_EQ(samplerUnit(shading, "uAerialInScatter"), GLint(slots::kAerialInScatter));
  EXPECT_EQ(samplerUnit(shading, "uAerialTransmittance"), GLint(slots::kAerialTransmittance));
  EXPECT_EQ(samplerUnit(shading, "uOverlay"), GLint(slots::kCloudOverlay));
  EXPECT_EQ(samplerUnit(shading, "uTransmittanceLut"), GLint(slots::kShadingTransmittanceLut));
  EXPECT_EQ(samplerUnit(shading, "uSkyViewLut"), GLint(slots::kShadingSkyViewLut));
  const gl::Program debug = gl::Program::compute(shaderLoader(), "debug/debug_view.comp.glsl");
  EXPECT_EQ(samplerUnit(debug, "uDepth"), GLint(slots::kDepth));
  EXPECT_EQ(samplerUnit(debug, "uMotion"), GLint(slots::kMotion));
  EXPECT_EQ(samplerUnit(debug, "uHdr"), GLint(slots::kDebugHdr));
  EXPECT_EQ(samplerUnit(debug, "uSky"), GLint(slots::kDebugSky));
  const gl::Program taa = gl::Program::compute(shaderLoader(), "post/taa.comp.glsl");
  EXPECT_EQ(samplerUnit(taa, "uCurrent"), GLint(slots::kTaaCurrent));
  EXPECT_EQ(samplerUnit(taa, "uHistory"), GLint(slots::kTaaHistory));
  EXPECT_EQ(samplerUnit(taa, "uMotion"), GLint(slots::kMotion));
  EXPECT_EQ(samplerUnit(taa, "uDepth"), GLint(slots::kDepth));
  const gl::Program composite = gl::Program::compute(shaderLoader(), "composite/composite.comp.glsl");
  EXPECT_EQ(samplerUnit(composite, "uHdr"), GLint(slots::kHdr));
  EXPECT_EQ(samplerUnit(composite, "uBloom"), GLint(slots::kBloomChain));
  EXPECT_NO_GL_ERRORS();
}

// Binding, size and member offsets of a program's std140 parameter block, from the driver.
struct BlockLayout {
  GLint binding = -1, size = -1;
  std::map<std::string, GLint> offsets;
};
BlockLayout blockLayout(const char* shader, const char* block, std::initializer_list<const char*> members) {
  const gl::Program p = gl::Program::compute(shaderLoader(), shader);
  BlockLayout out;
  const GLuint index = glGetProgramResourceIndex(p.id(), GL_UNIFORM_BLOCK, block);
  EXPECT_NE(index, GL_INVALID_INDEX) << block;
  const GLenum props[] = {GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE};
  GLint values[2] = {-1, -1};
  glGetProgramResourceiv(p.id(), GL_UNIFORM_BLOCK, index, 2, props, 2, nullptr, values);
  out.binding = values[0];
  out.size = values[1];
  for (const char* name : members) {
    const GLuint u = glGetProgramResourceIndex(p.id(), GL_UNIFORM, name);
    EXPECT_NE(u, GL_INVALID_INDEX) << name;
    const GLenum prop = GL_OFFSET;
    GLint off = -1;
    glGetProgramResourceiv(p.id(), GL_UNIFORM, u, 1, &prop, 1, nullptr, &off);
    out.offsets[name] = off;
  }
  return out;
}

TEST(Slots, ParameterBlocksMatchTheirStd140Mirrors) {
  REQUIRE_GL();
  using passes::LightingParams, passes::TaaParams, passes::DebugViewParams, passes::AdaptParams;
  const auto o = [](std::size_t v) { return static_cast<GLint>(v); };
  for (const char* shader : {"lighting/deferred.comp.glsl", "lighting/shading.comp.glsl"}) {
    const BlockLayout lighting =
        blockLayout(shader, "LightingParams",
                    {"uSkyColor", "uWriteSky", "uPrefilteredMaxMip", "uIblIntensity", "uAerialMaxDist"});
    EXPECT_EQ(lighting.binding, GLint(slots::kPassBlock)) << shader;
    EXPECT_EQ(lighting.size, o(sizeof(LightingParams))) << shader;
    EXPECT_EQ(lighting.offsets, (std::map<std::string, GLint>{
                                    {"uSkyColor", o(offsetof(LightingParams, skyColor))},
                                    {"uWriteSky", o(offsetof(LightingParams, writeSky))},
                                    {"uPrefilteredMaxMip", o(offsetof(LightingParams, prefilteredMaxMip))},
                                    {"uIblIntensity", o(offsetof(LightingParams, iblIntensity))},
                                    {"uAerialMaxDist", o(offsetof(LightingParams, aerialMaxDist))}}))
        << shader;
  }
  const BlockLayout taa =
      blockLayout("post/taa.comp.glsl", "TaaParams", {"uHistoryValid", "uBlend", "uGamma", "uClip"});
  EXPECT_EQ(taa.binding, GLint(slots::kPassBlock));
  EXPECT_EQ(taa.size, o(sizeof(TaaParams)));
  EXPECT_EQ(taa.offsets,
            (std::map<std::string, GLint>{{"uHistoryValid", o(offsetof(TaaParams, historyValid))},
                                          {"uBlend", o(offsetof(TaaParams, blend))},
                                          {"uGamma", o(offsetof(TaaParams, gamma))},
                                          {"uClip", o(offsetof(TaaParams, clip))}}));
  const BlockLayout debug = blockLayout("debug/debug_view.comp.glsl", "DebugViewParams",
                                        {"uDebugView", "uHasSky", "uLitExposure", "uSkyColor"});
  EXPECT_EQ(debug.binding, GLint(slots::kPassBlock));
  EXPECT_EQ(debug.size, o(sizeof(DebugViewParams)));
  EXPECT_EQ(debug.offsets,
            (std::map<std::string, GLint>{{"uDebugView", o(offsetof(DebugViewParams, view))},
                                          {"uHasSky", o(offsetof(DebugViewParams, hasSky))},
                                          {"uLitExposure", o(offsetof(DebugViewParams, litExposure))},
                                          {"uSkyColor", o(offsetof(DebugViewParams, skyColor))}}));
  const BlockLayout adapt = blockLayout("exposure/adapt.comp.glsl", "AdaptParams",
                                        {"uLowPercentile", "uHighPercentile", "uKey", "uMinExposure",
                                         "uMaxExposure", "uAlpha", "uAuto", "uFixedExposure"});
  EXPECT_EQ(adapt.binding, GLint(slots::kPassBlock));
  EXPECT_EQ(adapt.size, o(sizeof(AdaptParams)));
  EXPECT_EQ(adapt.offsets,
            (std::map<std::string, GLint>{{"uLowPercentile", o(offsetof(AdaptParams, lowPercentile))},
                                          {"uHighPercentile", o(offsetof(AdaptParams, highPercentile))},
                                          {"uKey", o(offsetof(AdaptParams, key))},
                                          {"uMinExposure", o(offsetof(AdaptParams, minExposure))},
                                          {"uMaxExposure", o(offsetof(AdaptParams, maxExposure))},
                                          {"uAlpha", o(offsetof(AdaptParams, alpha))},
                                          {"uAuto", o(offsetof(AdaptParams, autoExposure))},
                                          {"uFixedExposure", o(offsetof(AdaptParams, fixedExposure))}}));
  using passes::ExposureHistogramParams;
  const BlockLayout hist =
      blockLayout("exposure/histogram.comp.glsl", "ExposureHistogramParams", {"uStride"});
  EXPECT_EQ(hist.binding, GLint(slots::kPassBlock));
  EXPECT_EQ(hist.size, o(sizeof(ExposureHistogramParams)));
  EXPECT_EQ(hist.offsets,
            (std::map<std::string, GLint>{{"uStride", o(offsetof(ExposureHistogramParams, stride))}}));
  using passes::BloomDownParams, passes::BloomUpParams, passes::BloomMixParams;
  const BlockLayout down = blockLayout("post/bloom_down.comp.glsl", "BloomDownParams", {"uSrcLod", "uKaris"});
  EXPECT_EQ(down.binding, GLint(slots::kPassBlock));
  EXPECT_EQ(down.size, o(sizeof(BloomDownParams)));
  EXPECT_EQ(down.offsets, (std::map<std::string, GLint>{{"uSrcLod", o(offsetof(BloomDownParams, srcLod))},
                                                        {"uKaris", o(offsetof(BloomDownParams, karis))}}));
  const BlockLayout up =
      blockLayout("post/bloom_up.comp.glsl", "BloomUpParams", {"uLowLod", "uBaseLod", "uHasBase"});
  EXPECT_EQ(up.binding, GLint(slots::kPassBlock));
  EXPECT_EQ(up.size, o(sizeof(BloomUpParams)));
  EXPECT_EQ(up.offsets, (std::map<std::string, GLint>{{"uLowLod", o(offsetof(BloomUpParams, lowLod))},
                                                      {"uBaseLod", o(offsetof(BloomUpParams, baseLod))},
                                                      {"uHasBase", o(offsetof(BloomUpParams, hasBase))}}));
  // The mix pass and the composite that folds the mix in share the block (glsl/post/bloom_mix.glsl).
  for (const char* shader : {"post/bloom_mix.comp.glsl", "composite/composite.comp.glsl"}) {
    const BlockLayout mix = blockLayout(shader, "BloomMixParams", {"uIntensity", "uInvLevels"});
    EXPECT_EQ(mix.binding, GLint(slots::kPassBlock)) << shader;
    EXPECT_EQ(mix.size, o(sizeof(BloomMixParams))) << shader;
    EXPECT_EQ(mix.offsets,
              (std::map<std::string, GLint>{{"uIntensity", o(offsetof(BloomMixParams, intensity))},
                                            {"uInvLevels", o(offsetof(BloomMixParams, invLevels))}}))
        << shader;
  }
  EXPECT_NO_GL_ERRORS();
}

// The blocks that replaced GTAO's, the brush gizmo's and the IBL bake's loose uniforms.
TEST(Slots, GtaoGizmoAndSkyBakeBlocksMatchTheirStd140Mirrors) {
  REQUIRE_GL();
  using passes::GtaoHorizonParams, passes::GtaoFilterParams, passes::BrushGizmoParams, passes::SkyBakeParams;
  const auto o = [](std::size_t v) { return static_cast<GLint>(v); };
  using Offsets = std::map<std::string, GLint>;
  const BlockLayout horizon = blockLayout("gtao/horizon.comp.glsl", "GtaoHorizonParams",
                                          {"uSlices", "uSteps", "uRadius", "uFalloffMul", "uFalloffAdd",
                                           "uMaxRadiusPx", "uPower", "uFrameNoise"});
  EXPECT_EQ(horizon.binding, GLint(slots::kPassBlock));
  EXPECT_EQ(horizon.size, o(sizeof(GtaoHorizonParams)));
  EXPECT_EQ(horizon.offsets, (Offsets{{"uSlices", o(offsetof(GtaoHorizonParams, slices))},
                                      {"uSteps", o(offsetof(GtaoHorizonParams, steps))},
                                      {"uRadius", o(offsetof(GtaoHorizonParams, radius))},
                                      {"uFalloffMul", o(offsetof(GtaoHorizonParams, falloffMul))},
                                      {"uFalloffAdd", o(offsetof(GtaoHorizonParams, falloffAdd))},
                                      {"uMaxRadiusPx", o(offsetof(GtaoHorizonParams, maxRadiusPx))},
                                      {"uPower", o(offsetof(GtaoHorizonParams, power))},
                                      {"uFrameNoise", o(offsetof(GtaoHorizonParams, frameNoise))}}));
  for (const char* shader : {"gtao/denoise.comp.glsl", "gtao/upsample.comp.glsl"}) {
    const BlockLayout filter = blockLayout(shader, "GtaoFilterParams", {"uDepthTolerance"});
    EXPECT_EQ(filter.binding, GLint(slots::kPassBlock)) << shader;
    EXPECT_EQ(filter.size, o(sizeof(GtaoFilterParams))) << shader;
    EXPECT_EQ(filter.offsets, (Offsets{{"uDepthTolerance", o(offsetof(GtaoFilterParams, depthTolerance))}}))
        << shader;
  }
  for (const char* shader : {"gizmo/brush.comp.glsl", "lighting/shading.comp.glsl"}) {
    const BlockLayout gizmo =
        blockLayout(shader, "BrushGizmoParams",
                    {"uSphere", "uColor", "uAlpha", "uShapeFrame", "uShape", "uShapeHalf", "uPlaneOn",
                     "uPlane", "uPlaneColor", "uOrigin", "uRectMax"});
    EXPECT_EQ(gizmo.binding, GLint(slots::kGizmoBlock)) << shader;
    EXPECT_EQ(gizmo.size, o(sizeof(BrushGizmoParams))) << shader;
    EXPECT_EQ(gizmo.offsets, (Offsets{{"uSphere", o(offsetof(BrushGizmoParams, sphere))},
                                      {"uColor", o(offsetof(BrushGizmoParams, color))},
                                      {"uAlpha", o(offsetof(BrushGizmoParams, alpha))},
                                      {"uShapeFrame", o(offsetof(BrushGizmoParams, shapeFrame))},
                                      {"uShape", o(offsetof(BrushGizmoParams, shape))},
                                      {"uShapeHalf", o(offsetof(BrushGizmoParams, shapeHalf))},
                                      {"uPlaneOn", o(offsetof(BrushGizmoParams, planeOn))},
                                      {"uPlane", o(offsetof(BrushGizmoParams, plane))},
                                      {"uPlaneColor", o(offsetof(BrushGizmoParams, planeColor))},
                                      {"uOrigin", o(offsetof(BrushGizmoParams, origin))},
                                      {"uRectMax", o(offsetof(BrushGizmoParams, rectMax))}}))
        << shader;
  }
  const BlockLayout aerial = blockLayout("sky/aerial_lut.comp.glsl", "AerialLutParams", {"uMaxDist"});
  EXPECT_EQ(aerial.binding, GLint(slots::kPassBlock));
  EXPECT_EQ(aerial.size, o(sizeof(passes::AerialLutParams)));
  EXPECT_EQ(aerial.offsets, (Offsets{{"uMaxDist", o(offsetof(passes::AerialLutParams, maxDist))}}));
  const Offsets bakeOffsets{{"uOrigin", o(offsetof(SkyBakeParams, origin))},
                            {"uExposure", o(offsetof(SkyBakeParams, exposure))},
                            {"uTowardSun", o(offsetof(SkyBakeParams, towardSun))},
                            {"uRoughness", o(offsetof(SkyBakeParams, roughness))},
                            {"uSamples", o(offsetof(SkyBakeParams, samples))}};
  for (const char* shader : {"sky/panorama.comp.glsl", "sky/prefilter.comp.glsl", "sky/brdf_lut.comp.glsl",
                             "sky/sky_view_lut.comp.glsl"}) {
    const BlockLayout bake = blockLayout(shader, "SkyBakeParams",
                                         {"uOrigin", "uExposure", "uTowardSun", "uRoughness", "uSamples"});
    EXPECT_EQ(bake.binding, GLint(slots::kPassBlock)) << shader;
    EXPECT_EQ(bake.size, o(sizeof(SkyBakeParams))) << shader;
    EXPECT_EQ(bake.offsets, bakeOffsets) << shader;
  }
  EXPECT_NO_GL_ERRORS();
}

} // namespace
} // namespace terranaut::testing
