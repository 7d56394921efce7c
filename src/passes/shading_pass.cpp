// ShadingPass: one 8x8-workgroup compute dispatch over the render target, binding what the sky, the
// deferred lighting, the gizmo and the cloud composite passes bind, each at its own unit.
#include "passes/shading_pass.h"

#include "passes/slots.h"

#include <stdexcept>

namespace terranaut::passes {

namespace {
gl::Texture makeNoOverlay() {
  gl::Texture t({GL_TEXTURE_2D, GL_RGBA16F, 1, 1, 1, 1}, "shading.noOverlay");
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  t.upload(0, GL_RGBA, GL_FLOAT, zero);
  return t;
}
} // namespace

ShadingPass::ShadingPass(const gl::ShaderLoader& loader, int pcfSide, int cascadeCount, bool whiteAo)
    : program_(gl::Program::compute(loader, "lighting/shading.comp.glsl",
                                    lightingDefines(pcfSide, true, cascadeCount, whiteAo))),
      noOverlay_(makeNoOverlay()),
      shadowSampler_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_COMPARE_REF_TO_TEXTURE, GL_LEQUAL},
                     "shading.shadowCompare"),
      cubeSampler_({GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE}, "shading.cube"),
      linearSampler_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE}, "shading.linear") {}

ShadingPass::Outputs ShadingPass::add(rg::RenderGraph& graph, glm::ivec2 size, const Inputs& in) {
  struct Data {
    GBufferData g;
    rg::TextureHandle shadow, ao, irradiance, prefiltered, lut, cloudShadow, aerialIn, aerialT;
    rg::TextureHandle transmittance, skyView, overlay, hdr, lit;
    rg::BufferHandle cloudParams;
  };
  if (!(in.aerial.inScatter.valid() && in.aerial.transmittance.valid()))
    throw std::invalid_argument("ShadingPass: no aerial LUT");
  DeferredLightingPass::Params lp;
  lp.writeSky = false;
  lp.aerial = in.aerial;
  const Data& d = graph.addPass<Data>(
      "Shading",
      [&](rg::PassBuilder& b, Data& data) {
        data.g.albedo = b.read(in.gbuffer.albedo, rg::Usage::Sampled);
        data.g.normal = b.read(in.gbuffer.normal, rg::Usage::Sampled);
        data.g.material = b.read(in.gbuffer.material, rg::Usage::Sampled);
        data.g.depth = b.read(in.gbuffer.depth, rg::Usage::Sampled);
        data.shadow = b.read(in.shadow.cascades, rg::Usage::Sampled);
        data.ao = b.read(in.ao.ao, rg::Usage::Sampled);
        data.irradiance = b.read(in.ibl.irradiance, rg::Usage::Sampled);
        data.prefiltered = b.read(in.ibl.prefiltered, rg::Usage::Sampled);
        data.lut = b.read(in.ibl.brdfLut, rg::Usage::Sampled);
        data.cloudShadow = b.read(in.cloudShadow.map, rg::Usage::Sampled);
        data.aerialIn = b.read(in.aerial.inScatter, rg::Usage::Sampled);
        data.aerialT = b.read(in.aerial.transmittance, rg::Usage::Sampled);
        data.transmittance = b.read(in.skyLuts.transmittance, rg::Usage::Sampled);
        data.skyView = b.read(in.skyLuts.skyView, rg::Usage::Sampled);
        // One cloud block serves the cloud shadow lookup and the composite's stride: with clouds it is
        // the clouds' own (shadowU.w = 0 there when the frame has no shadow map), else the no-cloud one.
        if (in.clouds) {
          data.overlay = b.read(in.clouds->overlay, rg::Usage::Sampled);
          data.cloudParams = b.read(in.clouds->params, rg::Usage::Uniform);
        } else {
          data.cloudParams = b.read(in.cloudShadow.params, rg::Usage::Uniform);
        }
        const rg::TextureDesc desc{GL_TEXTURE_2D, GL_RGBA16F, size.x, size.y, 1, 1};
        data.hdr = b.write(b.create("hdr", desc), rg::Usage::StorageWrite);
        data.lit = b.write(b.create("hdr.lit", desc), rg::Usage::StorageWrite);
      },
      [this, lit = DeferredLightingPass::block(lp, in.ibl), gizmo = in.gizmo,
       atmosphere = in.atmosphereBlock](const Data& data, rg::PassResources& res) {
        params_.update(lit);
        gizmo_.update(gizmo);
        program_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kAlbedo, res.texture(data.g.albedo))
            .texture(slots::kNormal, res.texture(data.g.normal))
            .texture(slots::kMaterial, res.texture(data.g.material))
            .texture(slots::kDepth, res.texture(data.g.depth))
            .texture(slots::kAo, res.texture(data.ao), linearSampler_.id())
            .texture(slots::kShadowMap, res.texture(data.shadow), shadowSampler_.id())
            .texture(slots::kIrradiance, res.texture(data.irradiance), cubeSampler_.id())
            .texture(slots::kPrefiltered, res.texture(data.prefiltered), cubeSampler_.id())
            .texture(slots::kBrdfLut, res.texture(data.lut), linearSampler_.id())
            .texture(slots::kCloudShadow, res.texture(data.cloudShadow), linearSampler_.id())
            .texture(slots::kAerialInScatter, res.texture(data.aerialIn), linearSampler_.id())
            .texture(slots::kAerialTransmittance, res.texture(data.aerialT), linearSampler_.id())
            .texture(slots::kShadingTransmittanceLut, res.texture(data.transmittance))
            .texture(slots::kShadingSkyViewLut, res.texture(data.skyView))
            .texture(slots::kCloudOverlay, data.overlay.valid() ? res.texture(data.overlay) : noOverlay_.id())
            .uniformBuffer(slots::kCloudBlock, res.buffer(data.cloudParams))
            .uniformBuffer(slots::kAtmosphereBlock, atmosphere)
            .uniformBuffer(slots::kPassBlock, params_.id())
            .uniformBuffer(slots::kGizmoBlock, gizmo_.id())
            .image(slots::kOutImage, res.texture(data.hdr), GL_WRITE_ONLY, GL_RGBA16F)
            .image(slots::kShadingLitImage, res.texture(data.lit), GL_WRITE_ONLY, GL_RGBA16F);
        const auto& desc = res.desc(data.hdr);
        program_.dispatchCovering(desc.width, desc.height);
      });
  return {d.hdr, d.lit};
}

} // namespace terranaut::passes
