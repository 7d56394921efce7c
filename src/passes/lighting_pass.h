// DeferredLightingPass: compute pass turning the G-buffer, cascaded shadows, AO and the IBL maps
// into the HDR target. IBL comes from DynamicSky (the sky helper) or constant fallbacks made here.
#pragma once
#include "gl/bindings.h"
#include "gl/buffer.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "passes/render_data.h"
#include "render_graph/render_graph.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace terranaut::passes {

// GL names of the image-based-lighting maps. Zero ids select the built-in fallbacks.
struct IblTextures {
  GLuint irradiance = 0;  // cube, diffuse irradiance (already divided by pi is NOT assumed: radiance-like)
  GLuint prefiltered = 0; // cube with mips, GGX-prefiltered radiance, mip = roughness * (mips - 1)
  GLuint brdfLut = 0;     // 2D RG: (n.v, roughness) -> (scale, bias) on F0
  int prefilteredMips = 1;
  float intensity = 1.0f;
};

// std140 mirror of LightingParams (glsl/lighting/deferred_shade.glsl, binding slots::kPassBlock; the
// lighting pass and the merged shading pass, shading_pass.h).
struct LightingParams {
  glm::vec3 skyColor{0.0f};
  std::int32_t writeSky = 1; // fills the vec3's 16-byte slot
  float prefilteredMaxMip = 0.0f;
  float iblIntensity = 1.0f;
  float aerialMaxDist = 1.0f; // AERIAL_LUT only (AerialLutData::maxDist)
  float pad = 0.0f;
};
static_assert(sizeof(LightingParams) == 32 && offsetof(LightingParams, writeSky) == 12 &&
              offsetof(LightingParams, prefilteredMaxMip) == 16 &&
              offsetof(LightingParams, iblIntensity) == 20 && offsetof(LightingParams, aerialMaxDist) == 24);

// The lighting program's defines (glsl/lighting/deferred_shade.glsl), shared with the merged pass.
std::vector<std::string> lightingDefines(int pcfSide, bool aerialLut, int cascadeCount, bool whiteAo);

// What the deferred lighting samples, as a pass declared it: the G-buffer, the shadow map, AO, the IBL
// maps, the cloud shadow map and the aerial LUT (invalid handles when the program reads none). The
// DeferredLighting pass and the merged Shading pass (shading_pass.h) both declare and bind it this way.
struct LightingReads {
  GBufferData g;
  rg::TextureHandle shadow, ao, irradiance, prefiltered, lut, cloudShadow, aerialIn, aerialT;
};

class DeferredLightingPass {
public:
  // pcfSide: shadow PCF kernel side (4 = 16 taps, 2 = 4 taps; glsl/shadow/cascades.glsl).
  // aerialLut: the program applies Params::aerial (the low preset's froxel aerial perspective).
  // cascadeCount: the most cascades the frame draws; 1 compiles the cascade blend band out.
  // whiteAo: the frame has no AO pass (AoData is the 1x1 white map); the program reads 1 instead.
  // tiled: add() dispatches over TileClassify's geometry list (Params::geometryTiles, then required,
  // and writeSky false: a sky pass fills the rest; src/passes/tile_classify.h).
  explicit DeferredLightingPass(const gl::ShaderLoader& loader, int pcfSide = 4, bool aerialLut = false,
                                int cascadeCount = 4, bool whiteAo = false, bool tiled = false);
  void setIbl(const IblTextures& ibl) { ibl_ = ibl; }
  const IblTextures& ibl() const { return ibl_; }
  IblTextures fallbackIbl() const;

  // The maps setIbl() named, or the constant fallbacks, as graph imports (no sky feature).
  IblData importIbl(rg::RenderGraph& graph) const;
  struct Params {
    bool writeSky = true; // false when a sky pass already wrote the depth == 0 pixels of hdr
    glm::vec3 skyColor{0.0f};
    AerialLutData aerial;           // applied when the pass was built with aerialLut (then required)
    rg::BufferHandle geometryTiles; // TileListData::geometry when the pass was built tiled (then required)
  };
  // The LightingParams block for these params and IBL maps.
  static LightingParams block(const Params& params, const IblData& ibl);
  // Declares the reads of LightingReads (the cloud block is the caller's: the merged pass binds the
  // clouds' own); aerial: the aerial LUT, or nullptr for none. bindReads binds them at their units with
  // this pass's samplers.
  static LightingReads declareReads(rg::PassBuilder& b, const GBufferData& g, const ShadowData& shadow,
                                    const AoData& ao, const IblData& ibl, const CloudShadowData& clouds,
                                    const AerialLutData* aerial);
  void bindReads(gl::ScopedBindings& bind, rg::PassResources& res, const LightingReads& r) const;
  // The no-cloud-shadow map and zero cloud block as graph imports (clouds off).
  CloudShadowData noCloudShadow(rg::RenderGraph& graph) const;
  // Lights every geometry pixel of hdr (image store) from the G-buffer, shadows, AO, IBL and the
  // cloud shadow map (PlanetClouds::addShadowPass, or noCloudShadow()).
  rg::TextureHandle add(rg::RenderGraph& graph, rg::TextureHandle hdr, const GBufferData& gbuffer,
                        const ShadowData& shadow, const AoData& ao, const IblData& ibl,
                        const CloudShadowData& clouds, Params params);

private:
  gl::Program program_;
  bool aerialLut_, tiled_;
  gl::Texture fallbackIrradiance_, fallbackPrefiltered_, fallbackLut_, noCloudShadow_;
  gl::Buffer noCloudParams_; // zero cloud block: cShadowU.w = 0 reads as "no cloud shadow map"
  gl::Sampler shadowSampler_, cubeSampler_, linearSampler_;
  gl::UniformBlock<LightingParams> params_{"LightingParams"};
  IblTextures ibl_;
};

} // namespace terranaut::passes
