// DeferredLightingPass: one 8x8-workgroup compute dispatch over the render target, or over the tiles
// TileClassify listed as holding geometry.
#include "passes/lighting_pass.h"

#include "passes/cloud_layout.h"
#include "passes/slots.h"
#include "passes/tile_classify.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace terranaut::passes {

namespace {
// Constant ambient radiance used until DynamicSky's maps are wired: half the fallback sky colour, so
// shadowed sides stay readable without flattening the sun's modelling.
constexpr std::array<float, 4> kFallbackSky = {0.15f, 0.18f, 0.23f, 1.0f};

gl::Texture makeConstantCube(const char* label) {
  gl::Texture t({GL_TEXTURE_CUBE_MAP, GL_RGBA16F, 1, 1, 1, 1}, label);
  for (int face = 0; face < 6; ++face)
    t.upload(0, GL_RGBA, GL_FLOAT, kFallbackSky.data(), face, 1);
  return t;
}

// Karis' analytic fit of the split-sum BRDF (Black Ops II "EnvBRDFApprox"): close to the integrated
// LUT and cheap to build on the CPU, so the fallback needs no bake.
gl::Texture makeApproxBrdfLut() {
  constexpr int kSize = 32;
  std::vector<float> rg(kSize * kSize * 2);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float ndv = (static_cast<float>(x) + 0.5f) / kSize;
      const float rough = (static_cast<float>(y) + 0.5f) / kSize;
      const float c0[4] = {-1.0f, -0.0275f, -0.572f, 0.022f};
      const float c1[4] = {1.0f, 0.0425f, 1.04f, -0.04f};
      float r[4];
      for (int i = 0; i < 4; ++i)
        r[i] = rough * c0[i] + c1[i];
      const float a004 = std::fmin(r[0] * r[0], std::exp2(-9.28f * ndv)) * r[0] + r[1];
      rg[(y * kSize + x) * 2 + 0] = a004 * -1.04f + r[2];
      rg[(y * kSize + x) * 2 + 1] = a004 * 1.04f + r[3];
    }
  gl::Texture t({GL_TEXTURE_2D, GL_RG16F, kSize, kSize, 1, 1}, "lighting.fallbackBrdfLut");
  t.upload(0, GL_RG, GL_FLOAT, rg.data());
  return t;
}

const CloudUniforms kNoCloudParams{}; // shadowU.w = 0: cloudShadowTransmittance() returns 1

} // namespace

std::vector<std::string> lightingDefines(int pcfSide, bool aerialLut, int cascadeCount, bool whiteAo) {
  std::vector<std::string> d{"SHADOW_PCF_SIDE " + std::to_string(pcfSide),
                             "SHADOW_CASCADE_COUNT " + std::to_string(cascadeCount)};
  if (aerialLut)
    d.emplace_back("AERIAL_LUT");
  if (whiteAo)
    d.emplace_back("WHITE_AO");
  return d;
}

LightingParams DeferredLightingPass::block(const Params& params, const IblData& ibl) {
  LightingParams block;
  block.skyColor = params.skyColor;
  block.writeSky = params.writeSky ? 1 : 0;
  block.prefilteredMaxMip = static_cast<float>(ibl.prefilteredMips - 1);
  block.iblIntensity = ibl.intensity;
  block.aerialMaxDist = params.aerial.maxDist;
  return block;
}

namespace {
std::vector<std::string> withTileList(std::vector<std::string> defines, bool tiled) {
  if (tiled)
    defines.emplace_back("TILE_LIST");
  return defines;
}
} // namespace

DeferredLightingPass::DeferredLightingPass(const gl::ShaderLoader& loader, int pcfSide, bool aerialLut,
                                           int cascadeCount, bool whiteAo, bool tiled)
    : program_(gl::Program::compute(
          loader, "lighting/deferred.comp.glsl",
          withTileList(lightingDefines(pcfSide, aerialLut, cascadeCount, whiteAo), tiled))),
      aerialLut_(aerialLut), tiled_(tiled),
      fallbackIrradiance_(makeConstantCube("lighting.fallbackIrradiance")),
      fallbackPrefiltered_(makeConstantCube("lighting.fallbackPrefiltered")),
      fallbackLut_(makeApproxBrdfLut()),
      noCloudShadow_(gl::onePixelTexture(GL_RGBA16F, {0.0f, 0.0f, 0.0f, 0.0f}, "lighting.noCloudShadow")),
      noCloudParams_(gl::BufferDesc{sizeof(CloudUniforms), GL_DYNAMIC_STORAGE_BIT, &kNoCloudParams,
                                    "lighting.noCloudParams"}),
      shadowSampler_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_COMPARE_REF_TO_TEXTURE, GL_LEQUAL},
                     "lighting.shadowCompare"),
      cubeSampler_({GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE}, "lighting.cube"),
      linearSampler_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE}, "lighting.linear") {
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
}

IblTextures DeferredLightingPass::fallbackIbl() const {
  IblTextures f;
  f.irradiance = fallbackIrradiance_.id();
  f.prefiltered = fallbackPrefiltered_.id();
  f.brdfLut = fallbackLut_.id();
  f.prefilteredMips = 1;
  f.intensity = ibl_.intensity;
  return f;
}

IblData DeferredLightingPass::importIbl(rg::RenderGraph& graph) const {
  const IblTextures fb = fallbackIbl();
  IblTextures ibl = ibl_;
  if (!ibl.irradiance)
    ibl.irradiance = fb.irradiance;
  if (!ibl.prefiltered)
    ibl.prefiltered = fb.prefiltered, ibl.prefilteredMips = 1;
  if (!ibl.brdfLut)
    ibl.brdfLut = fb.brdfLut;
  IblData d;
  d.irradiance = graph.importTexture("ibl.irradiance", {GL_TEXTURE_CUBE_MAP, GL_RGBA16F}, ibl.irradiance);
  d.prefiltered = graph.importTexture(
      "ibl.prefiltered", {GL_TEXTURE_CUBE_MAP, GL_RGBA16F, 1, 1, 1, ibl.prefilteredMips}, ibl.prefiltered);
  d.brdfLut = graph.importTexture("ibl.brdfLut", {GL_TEXTURE_2D, GL_RG16F}, ibl.brdfLut);
  d.prefilteredMips = ibl.prefilteredMips;
  d.intensity = ibl.intensity;
  return d;
}

CloudShadowData DeferredLightingPass::noCloudShadow(rg::RenderGraph& graph) const {
  return CloudShadowData{
      graph.importTexture("lighting.noCloudShadow", noCloudShadow_.desc(), noCloudShadow_.id()),
      graph.importBuffer("lighting.noCloudParams", {sizeof(CloudUniforms)}, noCloudParams_.id())};
}

LightingReads DeferredLightingPass::declareReads(rg::PassBuilder& b, const GBufferData& g,
                                                 const ShadowData& shadow, const AoData& ao,
                                                 const IblData& ibl, const CloudShadowData& clouds,
                                                 const AerialLutData* aerial) {
  LightingReads r;
  r.g.albedo = b.read(g.albedo, rg::Usage::Sampled);
  r.g.normal = b.read(g.normal, rg::Usage::Sampled);
  r.g.material = b.read(g.material, rg::Usage::Sampled);
  r.g.depth = b.read(g.depth, rg::Usage::Sampled);
  r.shadow = b.read(shadow.cascades, rg::Usage::Sampled);
  r.ao = b.read(ao.ao, rg::Usage::Sampled);
  r.irradiance = b.read(ibl.irradiance, rg::Usage::Sampled);
  r.prefiltered = b.read(ibl.prefiltered, rg::Usage::Sampled);
  r.lut = b.read(ibl.brdfLut, rg::Usage::Sampled);
  r.cloudShadow = b.read(clouds.map, rg::Usage::Sampled);
  if (aerial) {
    r.aerialIn = b.read(aerial->inScatter, rg::Usage::Sampled);
    r.aerialT = b.read(aerial->transmittance, rg::Usage::Sampled);
  }
  return r;
}

void DeferredLightingPass::bindReads(gl::ScopedBindings& bind, rg::PassResources& res,
                                     const LightingReads& r) const {
  bind.texture(slots::kAlbedo, res.texture(r.g.albedo))
      .texture(slots::kNormal, res.texture(r.g.normal))
      .texture(slots::kMaterial, res.texture(r.g.material))
      .texture(slots::kDepth, res.texture(r.g.depth))
      .texture(slots::kAo, res.texture(r.ao), linearSampler_.id())
      .texture(slots::kShadowMap, res.texture(r.shadow), shadowSampler_.id())
      .texture(slots::kIrradiance, res.texture(r.irradiance), cubeSampler_.id())
      .texture(slots::kPrefiltered, res.texture(r.prefiltered), cubeSampler_.id())
      .texture(slots::kBrdfLut, res.texture(r.lut), linearSampler_.id())
      .texture(slots::kCloudShadow, res.texture(r.cloudShadow), linearSampler_.id());
  if (r.aerialIn.valid())
    bind.texture(slots::kAerialInScatter, res.texture(r.aerialIn), linearSampler_.id())
        .texture(slots::kAerialTransmittance, res.texture(r.aerialT), linearSampler_.id());
}

rg::TextureHandle DeferredLightingPass::add(rg::RenderGraph& graph, rg::TextureHandle hdr,
                                            const GBufferData& g, const ShadowData& shadow, const AoData& ao,
                                            const IblData& ibl, const CloudShadowData& clouds,
                                            Params params) {
  struct Data {
    LightingReads in;
    rg::TextureHandle hdr;
    rg::BufferHandle cloudParams, tiles;
  };
  if (aerialLut_ && !(params.aerial.inScatter.valid() && params.aerial.transmittance.valid()))
    throw std::invalid_argument("DeferredLightingPass: built with aerialLut but given no aerial LUT");
  if (tiled_ != params.geometryTiles.valid() || (tiled_ && params.writeSky))
    throw std::invalid_argument(tiled_ ? "DeferredLightingPass: built tiled but given no geometry tiles or "
                                         "asked to write the sky (the tiles skip sky-only tiles)"
                                       : "DeferredLightingPass: given geometry tiles but not built tiled");
  const Data& d = graph.addPass<Data>(
      "DeferredLighting",
      [&](rg::PassBuilder& b, Data& data) {
        data.in = declareReads(b, g, shadow, ao, ibl, clouds, aerialLut_ ? &params.aerial : nullptr);
        data.cloudParams = b.read(clouds.params, rg::Usage::Uniform);
        if (params.geometryTiles.valid())
          data.tiles = readTileList(b, params.geometryTiles);
        data.hdr = b.write(hdr, rg::Usage::StorageWrite);
      },
      [this, lit = block(params, ibl)](const Data& data, rg::PassResources& res) {
        params_.update(lit);
        program_.use();
        gl::ScopedBindings bind;
        bindReads(bind, res, data.in);
        bind.uniformBuffer(slots::kCloudBlock, res.buffer(data.cloudParams))
            .uniformBuffer(slots::kPassBlock, params_.id())
            .image(slots::kOutImage, res.texture(data.hdr), GL_WRITE_ONLY, GL_RGBA16F);
        if (data.tiles.valid()) { // the tiles holding a geometry pixel only
          dispatchOverTiles(bind, program_, res.buffer(data.tiles));
          return;
        }
        const auto& desc = res.desc(data.hdr);
        program_.dispatchCovering(desc.width, desc.height);
      });
  return d.hdr;
}

} // namespace terranaut::passes
