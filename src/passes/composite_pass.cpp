// CompositePass: composite and debug-view compute dispatches (8x8 groups over the output).
#include "passes/composite_pass.h"

namespace terranaut::passes {

CompositePass::CompositePass(const gl::ShaderLoader& loader)
    : composite_(gl::Program::compute(loader, "composite/composite.comp.glsl")),
      debug_(gl::Program::compute(loader, "debug/debug_view.comp.glsl")),
      shadowSampler_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE, GL_COMPARE_REF_TO_TEXTURE, GL_LEQUAL},
                     "composite.shadowCompare"),
      linearSampler_({GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE}, "composite.linear") {}

void CompositePass::addToGraph(rg::RenderGraph& graph, DebugView view, rg::TextureHandle output,
                               glm::vec3 skyColor, float litExposure) {
  if (view == DebugView::Final) addComposite(graph, output);
  else addDebugView(graph, view, output, skyColor, litExposure);
}

void CompositePass::addComposite(rg::RenderGraph& graph, rg::TextureHandle output) {
  struct Data {
    rg::TextureHandle hdr, out;
    rg::BufferHandle exposure;
  };
  rg::Blackboard& bb = graph.blackboard();
  const Data& d = graph.addPass<Data>(
      "Composite",
      [&](rg::PassBuilder& b, Data& data) {
        data.hdr = b.read(bb.get<HdrData>().hdr, rg::Usage::Sampled);
        data.exposure = b.read(bb.get<ExposureData>().exposure, rg::Usage::SsboRead);
        data.out = b.write(output, rg::Usage::StorageWrite);
        b.sideEffect();
      },
      [this](const Data& data, rg::PassResources& res) {
        composite_.use();
        glBindTextureUnit(0, res.texture(data.hdr));
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, res.buffer(data.exposure));
        glBindImageTexture(0, res.texture(data.out), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
        const auto& desc = res.desc(data.out);
        composite_.dispatchCovering(desc.width, desc.height);
      });
  bb.add<OutputData>(OutputData{d.out});
}

void CompositePass::addDebugView(rg::RenderGraph& graph, DebugView view, rg::TextureHandle output,
                                 glm::vec3 skyColor, float litExposure) {
  struct Data {
    rg::TextureHandle albedo, normal, depth, motion, ao, shadow, hdr, sky, out;
    bool hasSky = false;
  };
  rg::Blackboard& bb = graph.blackboard();
  const Data& d = graph.addPass<Data>(
      "DebugView",
      [&](rg::PassBuilder& b, Data& data) {
        const GBufferData& g = bb.get<GBufferData>();
        data.albedo = b.read(g.albedo, rg::Usage::Sampled);
        data.normal = b.read(g.normal, rg::Usage::Sampled);
        data.depth = b.read(g.depth, rg::Usage::Sampled);
        data.motion = b.read(g.motion, rg::Usage::Sampled);
        data.ao = b.read(bb.get<AoData>().ao, rg::Usage::Sampled);
        data.shadow = b.read(bb.get<ShadowData>().cascades, rg::Usage::Sampled);
        data.hdr = b.read(bb.get<HdrData>().hdr, rg::Usage::Sampled);
        if (const SkyData* sky = bb.tryGet<SkyData>()) {
          data.sky = b.read(sky->sky, rg::Usage::Sampled);
          data.hasSky = true;
        }
        data.out = b.write(output, rg::Usage::StorageWrite);
        b.sideEffect();
      },
      [this, view, skyColor, litExposure](const Data& data, rg::PassResources& res) {
        debug_.use();
        const rg::TextureHandle inputs[] = {data.albedo, data.normal, data.depth, data.motion,
                                            data.ao,     data.shadow, data.hdr};
        for (GLuint unit = 0; unit < 7; ++unit) glBindTextureUnit(unit, res.texture(inputs[unit]));
        glBindTextureUnit(7, data.hasSky ? res.texture(data.sky) : res.texture(data.hdr));
        glBindSampler(4, linearSampler_.id());
        glBindSampler(5, shadowSampler_.id());
        glUniform1i(debug_.uniform("uDebugView"), static_cast<int>(view));
        glUniform1i(debug_.uniform("uHasSky"), data.hasSky ? 1 : 0);
        glUniform3f(debug_.uniform("uSkyColor"), skyColor.x, skyColor.y, skyColor.z);
        glUniform1f(debug_.uniform("uLitExposure"), litExposure);
        glBindImageTexture(0, res.texture(data.out), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
        const auto& desc = res.desc(data.out);
        debug_.dispatchCovering(desc.width, desc.height);
        glBindSampler(4, 0);
        glBindSampler(5, 0);
      });
  bb.add<OutputData>(OutputData{d.out});
}

} // namespace terranaut::passes
