// ShadingPass: one 8x8-workgroup compute dispatch over the render target, binding what the sky, the
// deferred lighting, the gizmo and the cloud composite passes bind, each at its own unit.
#include "passes/shading_pass.h"

#include "passes/slots.h"

#include <stdexcept>

namespace terranaut::passes {

ShadingPass::ShadingPass(const gl::ShaderLoader& loader, const DeferredLightingPass& lighting, int pcfSide,
                         int cascadeCount, bool whiteAo)
    : lighting_(lighting),
      program_(gl::Program::compute(loader, "lighting/shading.comp.glsl",
                                    lightingDefines(pcfSide, true, cascadeCount, whiteAo))),
      noOverlay_(gl::onePixelTexture(GL_RGBA16F, {0.0f, 0.0f, 0.0f, 0.0f}, "shading.noOverlay")) {}

ShadingPass::Outputs ShadingPass::add(rg::RenderGraph& graph, glm::ivec2 size, const Inputs& in) {
  struct Data {
    LightingReads inputs;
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
        data.inputs = DeferredLightingPass::declareReads(b, in.gbuffer, in.shadow, in.ao, in.ibl,
                                                         in.cloudShadow, &in.aerial);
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
        lighting_.bindReads(bind, res, data.inputs);
        bind.texture(slots::kShadingTransmittanceLut, res.texture(data.transmittance))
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
