// CompositePass: composite and debug-view compute dispatches (8x8 groups over the output).
#include "passes/composite_pass.h"

#include "gl/bindings.h"
#include "passes/slots.h"

namespace terranaut::passes {

CompositePass::CompositePass(const gl::ShaderLoader& loader)
    : composite_(gl::Program::compute(loader, "composite/composite.comp.glsl")),
      debug_(gl::Program::compute(loader, "debug/debug_view.comp.glsl")),
      shadowSampler_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_COMPARE_REF_TO_TEXTURE, GL_LEQUAL},
                     "composite.shadowCompare"),
      linearSampler_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE}, "composite.linear") {}

rg::TextureHandle CompositePass::add(rg::RenderGraph& graph, DebugView view, const FrameResources& frame,
                                     rg::TextureHandle output, Params params) {
  return view == DebugView::Final ? addComposite(graph, frame, output)
                                  : addDebugView(graph, view, frame, output, params);
}

rg::TextureHandle CompositePass::addComposite(rg::RenderGraph& graph, const FrameResources& frame,
                                              rg::TextureHandle output) {
  struct Data {
    rg::TextureHandle hdr, bloom, out;
    rg::BufferHandle exposure;
  };
  const Data& d = graph.addPass<Data>(
      "Composite",
      [&](rg::PassBuilder& b, Data& data) {
        data.hdr = b.read(frame.hdr, rg::Usage::Sampled);
        if (frame.bloom.chain.valid()) // textureLod 0 of the chain
          data.bloom = b.read(frame.bloom.chain, rg::Usage::Sampled, rg::Subresource::mip(0));
        data.exposure = b.read(frame.exposure.exposure, rg::Usage::SsboRead);
        data.out = b.write(output, rg::Usage::StorageWrite);
        b.sideEffect();
      },
      [this, bloom = frame.bloom](const Data& data, rg::PassResources& res) {
        composite_.use();
        gl::ScopedBindings bind;
        // The linear sampler is the upsample when the render scale is below 1, and the bloom
        // chain's (half the render size) always.
        bind.texture(slots::kHdr, res.texture(data.hdr), linearSampler_.id())
            .storageBuffer(slots::kExposureState, res.buffer(data.exposure))
            .image(slots::kOutImage, res.texture(data.out), GL_WRITE_ONLY, GL_RGBA8);
        BloomMixParams mix; // intensity 0: the shader samples no chain
        if (data.bloom.valid()) {
          bind.texture(slots::kBloomChain, res.texture(data.bloom), linearSampler_.id());
          mix = {bloom.intensity, bloom.invLevels, {}};
        }
        bloomParams_.update(mix);
        bind.uniformBuffer(slots::kPassBlock, bloomParams_.id());
        const auto& desc = res.desc(data.out);
        composite_.dispatchCovering(desc.width, desc.height);
      });
  return d.out;
}

rg::TextureHandle CompositePass::addDebugView(rg::RenderGraph& graph, DebugView view,
                                              const FrameResources& frame, rg::TextureHandle output,
                                              Params params) {
  struct Data {
    rg::TextureHandle albedo, normal, depth, motion, ao, shadow, hdr, out;
  };
  const Data& d = graph.addPass<Data>(
      "DebugView",
      [&](rg::PassBuilder& b, Data& data) {
        const GBufferData& g = frame.gbuffer;
        data.albedo = b.read(g.albedo, rg::Usage::Sampled);
        data.normal = b.read(g.normal, rg::Usage::Sampled);
        data.depth = b.read(g.depth, rg::Usage::Sampled);
        data.motion = b.read(g.motion, rg::Usage::Sampled);
        data.ao = b.read(frame.ao.ao, rg::Usage::Sampled);
        data.shadow = b.read(frame.shadow.cascades, rg::Usage::Sampled);
        data.hdr = b.read(frame.hdr, rg::Usage::Sampled);
        data.out = b.write(output, rg::Usage::StorageWrite);
        b.sideEffect();
      },
      [this, view, params](const Data& data, rg::PassResources& res) {
        debug_.use();
        gl::ScopedBindings bind;
        bind.texture(slots::kAlbedo, res.texture(data.albedo))
            .texture(slots::kNormal, res.texture(data.normal))
            .texture(slots::kDepth, res.texture(data.depth))
            .texture(slots::kMotion, res.texture(data.motion))
            .texture(slots::kAo, res.texture(data.ao), linearSampler_.id())
            .texture(slots::kShadowMap, res.texture(data.shadow), shadowSampler_.id())
            .texture(slots::kDebugHdr, res.texture(data.hdr))
            .texture(slots::kDebugSky, res.texture(data.hdr)) // the sky view shows the HDR where depth == 0
            .image(slots::kOutImage, res.texture(data.out), GL_WRITE_ONLY, GL_RGBA8);
        DebugViewParams block;
        block.view = static_cast<int>(view);
        block.hasSky = params.hasSky ? 1 : 0;
        block.litExposure = params.litExposure;
        block.skyColor = params.skyColor;
        debugParams_.update(block);
        bind.uniformBuffer(slots::kPassBlock, debugParams_.id());
        const auto& desc = res.desc(data.out);
        debug_.dispatchCovering(desc.width, desc.height);
      });
  return d.out;
}

} // namespace terranaut::passes
