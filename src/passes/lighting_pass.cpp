// DeferredLightingPass: one 8x8-workgroup compute dispatch over the render target.
#include "passes/lighting_pass.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace terranaut::passes {

namespace {
// Constant ambient radiance used until DynamicSky's maps are wired: half the fallback sky colour, so
// shadowed sides stay readable without flattening the sun's modelling.
constexpr std::array<float, 4> kFallbackSky = {0.15f, 0.18f, 0.23f, 1.0f};

gl::Texture makeConstantCube(const char* label) {
  gl::Texture t({GL_TEXTURE_CUBE_MAP, GL_RGBA16F, 1, 1, 1, 1}, label);
  for (int face = 0; face < 6; ++face) t.upload(0, GL_RGBA, GL_FLOAT, kFallbackSky.data(), face, 1);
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
      for (int i = 0; i < 4; ++i) r[i] = rough * c0[i] + c1[i];
      const float a004 = std::fmin(r[0] * r[0], std::exp2(-9.28f * ndv)) * r[0] + r[1];
      rg[(y * kSize + x) * 2 + 0] = a004 * -1.04f + r[2];
      rg[(y * kSize + x) * 2 + 1] = a004 * 1.04f + r[3];
    }
  gl::Texture t({GL_TEXTURE_2D, GL_RG16F, kSize, kSize, 1, 1}, "lighting.fallbackBrdfLut");
  t.upload(0, GL_RG, GL_FLOAT, rg.data());
  return t;
}
} // namespace

DeferredLightingPass::DeferredLightingPass(const gl::ShaderLoader& loader, int pcfSide)
    : program_(gl::Program::compute(loader, "lighting/deferred.comp.glsl",
                                    {"SHADOW_PCF_SIDE " + std::to_string(pcfSide)})),
      fallbackIrradiance_(makeConstantCube("lighting.fallbackIrradiance")),
      fallbackPrefiltered_(makeConstantCube("lighting.fallbackPrefiltered")), fallbackLut_(makeApproxBrdfLut()),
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

void DeferredLightingPass::addToGraph(rg::RenderGraph& graph, glm::ivec2 size, glm::vec3 skyColor) {
  struct Data {
    GBufferData g;
    rg::TextureHandle shadow, ao, irradiance, prefiltered, lut, hdr;
    bool writeSky = true;
  };
  rg::Blackboard& bb = graph.blackboard();
  IblData iblData;
  if (const IblData* published = bb.tryGet<IblData>()) {
    iblData = *published;
  } else {
    const IblTextures fb = fallbackIbl();
    IblTextures ibl = ibl_;
    if (!ibl.irradiance) ibl.irradiance = fb.irradiance;
    if (!ibl.prefiltered) ibl.prefiltered = fb.prefiltered, ibl.prefilteredMips = 1;
    if (!ibl.brdfLut) ibl.brdfLut = fb.brdfLut;
    iblData.irradiance = graph.importTexture("ibl.irradiance", {GL_TEXTURE_CUBE_MAP, GL_RGBA16F}, ibl.irradiance);
    iblData.prefiltered = graph.importTexture(
        "ibl.prefiltered", {GL_TEXTURE_CUBE_MAP, GL_RGBA16F, 1, 1, 1, ibl.prefilteredMips}, ibl.prefiltered);
    iblData.brdfLut = graph.importTexture("ibl.brdfLut", {GL_TEXTURE_2D, GL_RG16F}, ibl.brdfLut);
    iblData.prefilteredMips = ibl.prefilteredMips;
    iblData.intensity = ibl.intensity;
  }

  const Data& d = graph.addPass<Data>(
      "DeferredLighting",
      [&](rg::PassBuilder& b, Data& data) {
        const GBufferData& g = bb.get<GBufferData>();
        data.g.albedo = b.read(g.albedo, rg::Usage::Sampled);
        data.g.normal = b.read(g.normal, rg::Usage::Sampled);
        data.g.material = b.read(g.material, rg::Usage::Sampled);
        data.g.depth = b.read(g.depth, rg::Usage::Sampled);
        data.shadow = b.read(bb.get<ShadowData>().cascades, rg::Usage::Sampled);
        data.ao = b.read(bb.get<AoData>().ao, rg::Usage::Sampled);
        data.irradiance = b.read(iblData.irradiance, rg::Usage::Sampled);
        data.prefiltered = b.read(iblData.prefiltered, rg::Usage::Sampled);
        data.lut = b.read(iblData.brdfLut, rg::Usage::Sampled);
        rg::TextureHandle hdr;
        if (const HdrData* sky = bb.tryGet<HdrData>(); sky && sky->skyWritten) {
          hdr = sky->hdr;
          data.writeSky = false;
        } else {
          hdr = b.create("hdr", {GL_TEXTURE_2D, GL_RGBA16F, size.x, size.y, 1, 1});
        }
        data.hdr = b.write(hdr, rg::Usage::StorageWrite);
      },
      [this, skyColor, mips = iblData.prefilteredMips, intensity = iblData.intensity](const Data& data,
                                                                              rg::PassResources& res) {
        program_.use();
        const rg::TextureHandle inputs[] = {data.g.albedo, data.g.normal, data.g.material, data.g.depth,
                                            data.ao,       data.shadow,   data.irradiance, data.prefiltered,
                                            data.lut};
        for (GLuint unit = 0; unit < 9; ++unit) glBindTextureUnit(unit, res.texture(inputs[unit]));
        glBindSampler(4, linearSampler_.id());
        glBindSampler(5, shadowSampler_.id());
        glBindSampler(6, cubeSampler_.id());
        glBindSampler(7, cubeSampler_.id());
        glBindSampler(8, linearSampler_.id());
        glUniform1i(program_.uniform("uWriteSky"), data.writeSky ? 1 : 0);
        glUniform3f(program_.uniform("uSkyColor"), skyColor.x, skyColor.y, skyColor.z);
        glUniform1f(program_.uniform("uPrefilteredMaxMip"), static_cast<float>(mips - 1));
        glUniform1f(program_.uniform("uIblIntensity"), intensity);
        const auto& desc = res.desc(data.hdr);
        glBindImageTexture(0, res.texture(data.hdr), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        program_.dispatchCovering(desc.width, desc.height);
        for (GLuint unit = 4; unit < 9; ++unit) glBindSampler(unit, 0);
      });
  bb.add<HdrData>(HdrData{d.hdr, true});
}

} // namespace terranaut::passes
